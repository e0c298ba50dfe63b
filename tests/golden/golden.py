#!/usr/bin/python3
"""Golden frames: render every row of manifest.txt headlessly and compare with tests/golden/.

  golden.py check  --runner R --backend egl|osmesa --out DIR [--exact-as REFERENCE_RUNNER]
                         each frame vs its golden (TOLERANCE) and vs the hash record of this
                         renderer; --exact-as: pixels must equal the hash record, or where this
                         renderer has none, the frames REFERENCE_RUNNER renders here
  golden.py backends --runner R --out DIR      EGL and OSMesa agree with each other
  golden.py backends --frames EGL_DIR OSMESA_DIR    the same, on frames `check` rendered
  golden.py variants --runner R --out DIR [--qemu-cpu MODEL]
                         the goldens under emulated CPUs (VARIANTS): each within TOLERANCE,
                         and the hash record kept wherever the renderer is the recorded one
  golden.py regen  --runner R                  the one explicit command that rewrites goldens
                                               and hashes (commit says why)
  golden.py record-hashes --runner R           adds this renderer's hashes (frames must pass)
  golden.py selftest                           proves the comparison goes red
  golden.py compare A.png B.png [--diff D.png] one pair, for other tests

Goldens are backend independent (one PNG per row, rendered through EGL); both back ends must
match it within TOLERANCE. The frames do not depend on the CPU: the runner's float maths are
its own (src/platform/native/portable_math.cpp) and it holds llvmpipe's code to SSE4.1 at 128
bits (src/platform/headless/backend.cpp), so two x86-64 machines with the same Mesa render the
same bits. hashes.txt records the SHA-256 of each frame's pixels per back end under the key of
what can change them: Mesa's GL_VERSION, its GL_RENDERER (LLVM version, vector width), the
CPU features llvmpipe was held to and the CPU's vendor (cpu_vendor). A mismatch under a
recorded key fails; a key with no record is one note line.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
MANIFEST = os.path.join(HERE, "manifest.txt")
HASHES = os.path.join(HERE, "hashes.txt")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "lib"))
import test_time  # noqa: E402

# What a regression is, measured by `golden.py variants` and by goldens rendered on other
# machines (issue 23; 19 rows at 640x360, Mesa 22.3.6, on an AMD EPYC with AVX2 and FMA):
#   the goldens of main at 42bd9e1 (recorded on another machine, llvmpipe unpinned, glibc's
#   libm) against this one's frames: PSNR 56.5 dB worst (intro 34 s), p99.9 2 levels, up to
#   30 % of the pixels off by 1, max abs 31 (one pixel FXAA blurred on one machine and not on
#   the other), largest blob of pixels off by more than BLOB_LEVEL: 2 pixels;
#   qemu-x86_64 (-cpu Nehalem and -cpu EPYC-Rome render the same bits) against this EPYC, the
#   robot at 0 s: PSNR 54.6 dB, p99.9 2, blob 2, max abs 28, 42 % changed; qemu against the old
#   machine's golden: PSNR 53.9 dB, p99.9 3, blob 2, the worst pair of the survey;
#   llvmpipe with the CPU's own FMA/AVX2 at 256 bits against SSE4.1 at 128: PSNR 69.6 dB
#   worst, p99.9 1, max abs 10, blob 2; SSE4.1 at 256 bits (other code paths for 8-wide
#   vectors): PSNR 53.0 dB worst, p99.9 3, blob 2, max abs 32, 58 % changed, the worst
#   variant; glibc's non-FMA/AVX2 libm: identical frames.
# Bounds: PSNR 48.5 dB (2.8 times the worst error energy), p99.9 at most 6 levels (twice the
# worst), no blob over 24 pixels (12 times): flipped edge pixels pass, while a shifted frame
# time, a missing pass, one glyph, a patch that changed or a global shift of 1 level (PSNR
# 48.1 dB) fail. max abs bounds nothing (one flipped pixel can be 30 off) and is printed.
TOLERANCE = {"min_psnr": 48.5, "max_p999": 6, "max_blob": 24}
BLOB_LEVEL = 4  # a pixel belongs to a blob when a channel differs by more than this

# CPUs emulated on this machine (golden.py variants). The runner holds llvmpipe to SSE4.1 by
# itself; GALLIUM_OVERRIDE_CPU_CAPS=native (a name Mesa does not know) lets llvmpipe use what
# the CPU has, as an unpinned runner or the exe under Wine would. glibc 2.36's tunable names
# (sysdeps/x86/cpu-tunables.c): AVX, AVX2, FMA, FMA4; a leading '-' turns one off for the ifunc
# choice of libm, string and memory functions.
NO_FMA_AVX2 = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX"
VARIANTS = [
    ("default", {}),
    ("glibc-no-fma-avx2", {"GLIBC_TUNABLES": NO_FMA_AVX2}),
    ("llvmpipe-native", {"GALLIUM_OVERRIDE_CPU_CAPS": "native"}),
    ("llvmpipe-sse4.1-256", {"GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1", "LP_NATIVE_VECTOR_WIDTH": "256"}),
    ("native-and-glibc-no-fma", {"GALLIUM_OVERRIDE_CPU_CAPS": "native", "GLIBC_TUNABLES": NO_FMA_AVX2}),
]
PINNED_CAPS = "sse4.1"  # what the runner sets when GALLIUM_OVERRIDE_CPU_CAPS is unset


class Row:
    def __init__(self, scene, time, size, line):
        self.scene, self.time, self.size, self.line = scene, float(time), size, line

    @property
    def golden_name(self):
        return f"{self.scene}_{self.size}_{self.time:.3f}.png"

    def render_name(self, backend):
        return f"{self.scene}_{backend}_{self.size}_{self.time:.3f}.png"


def read_manifest(path=MANIFEST):
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            text = line.split("#", 1)[0].strip()
            if not text:
                continue
            fields = text.split()
            if len(fields) != 3:
                sys.exit(f"{path}:{number}: want 'scene time WxH', got {text!r}")
            rows.append(Row(*fields, line=number))
    return rows


def load_rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int16)


def pixel_hash(path):
    return hashlib.sha256(np.asarray(Image.open(path).convert("RGB")).tobytes()).hexdigest()


def difference(a, b):
    """(max abs difference, PSNR in dB) of two same-sized RGB arrays."""
    if a.shape != b.shape:
        return 255, 0.0
    d = np.abs(a.astype(np.int16) - b.astype(np.int16))
    mse = float(np.mean(d.astype(np.float64) ** 2))
    psnr = float("inf") if mse == 0 else 10 * np.log10(255.0 ** 2 / mse)
    return int(d.max()), psnr


def largest_blob(mask):
    """Pixels in the largest 8-connected group of True in a 2-D mask."""
    h, w = mask.shape
    seen = np.zeros(mask.shape, dtype=bool)
    best = 0
    for y0, x0 in zip(*np.nonzero(mask)):
        if seen[y0, x0]:
            continue
        seen[y0, x0] = True
        stack, count = [(y0, x0)], 0
        while stack:
            y, x = stack.pop()
            count += 1
            for yy in (y - 1, y, y + 1):
                for xx in (x - 1, x, x + 1):
                    if 0 <= yy < h and 0 <= xx < w and mask[yy, xx] and not seen[yy, xx]:
                        seen[yy, xx] = True
                        stack.append((yy, xx))
        best = max(best, count)
    return best


def frame_stats(a, b):
    """What one frame's difference looks like: max abs, PSNR, 99.9th percentile, largest blob,
    share of pixels changed at all."""
    if a.shape != b.shape:
        return {"max_abs": 255, "psnr": 0.0, "p999": 255, "blob": a.shape[0] * a.shape[1], "changed": 1.0}
    d = np.abs(a.astype(np.int16) - b.astype(np.int16))
    max_abs, psnr = difference(a, b)
    per_pixel = d.max(axis=2)
    return {"max_abs": max_abs, "psnr": psnr, "p999": int(np.percentile(d, 99.9)),
            "blob": largest_blob(per_pixel > BLOB_LEVEL), "changed": float(np.mean(per_pixel > 0))}


def within_tolerance(s, tolerance=TOLERANCE):
    return (s["psnr"] >= tolerance["min_psnr"] and s["p999"] <= tolerance["max_p999"]
            and s["blob"] <= tolerance["max_blob"])


def describe(s):
    return (f"PSNR {s['psnr']:6.2f} dB, p99.9 {s['p999']}, blob {s['blob']} px, "
            f"max abs {s['max_abs']}, {100 * s['changed']:.2f} % changed")


def describe_tolerance(t=TOLERANCE):
    return f"PSNR >= {t['min_psnr']}, p99.9 <= {t['max_p999']}, blob <= {t['max_blob']} px"


def write_diff(a, b, path):
    if a.shape != b.shape:
        return
    d = np.abs(a - b).max(axis=2)
    scaled = np.clip(d * 8, 0, 255).astype(np.uint8)
    Image.fromarray(scaled, "L").save(path)


def render(runner, backend, rows, out, env=None, wrapper=()):
    """One runner process per (scene, size): precalc once, all instants."""
    os.makedirs(out, exist_ok=True)
    groups = {}
    for r in rows:
        groups.setdefault((r.scene, r.size), []).append(r)
    for (scene, size), group in groups.items():
        cmd = [*wrapper, runner, "render", "--backend", backend, "--scene", scene, "--size", size,
               "--out", out, "--gl-debug"]  # a GL error or performance warning fails the frame
        for r in group:
            cmd += ["--time", f"{r.time:.3f}"]
        try:
            result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                    env=env, timeout=test_time.scaled(120 * (20 if wrapper else 1)))
        except subprocess.TimeoutExpired:
            sys.exit(f"render hung ({' '.join(cmd)}): still running after its time limit")
        if result.returncode != 0:
            sys.exit(f"render failed ({' '.join(cmd)}):\n{result.stderr}")


# ---- the hash record, keyed by what changes the pixels ------------------------------------------

def cpu_vendor():
    """The CPU class of the key: its vendor. Held to SSE4.1, llvmpipe's code computes with IEEE
    operations only, which every x86-64 CPU rounds alike; under qemu-user the Nehalem and
    EPYC-Rome models rendered the same bits (LLVM tunes for the CPU's name, which changed
    nothing), so the model is left out. The vendor stays in: a vendor's approximate
    instructions (rcpps, rsqrtps) are its own, should a Mesa ever emit them."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                name, _, value = line.partition(":")
                if name.strip() == "vendor_id":
                    return value.strip()
    except OSError:
        pass
    return "unknown CPU"


def renderer_key(runner, env=None, cpu=None):
    """'GL_VERSION | GL_RENDERER | cpu CAPS | VENDOR' of the renderer the runner gets under env."""
    env = dict(os.environ if env is None else env)
    r = subprocess.run([runner, "info", "--scene", "shadow"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, env=env, timeout=test_time.scaled(120))
    if r.returncode != 0:
        sys.exit(f"{runner} info failed: {r.stderr.strip()}")
    info = json.loads(r.stdout)
    caps = env.get("GALLIUM_OVERRIDE_CPU_CAPS", PINNED_CAPS)
    return f"{info['gl_version']} | {info['gl_renderer']} | cpu {caps} | {cpu or cpu_vendor()}"


def read_hashes():
    """{key: {(golden name, backend): digest}}; a line 'key: K' starts K's section."""
    record, key = {}, None
    if os.path.exists(HASHES):
        with open(HASHES) as f:
            for line in f:
                if line.startswith("key: "):
                    key = line[5:].strip()
                    record.setdefault(key, {})
                elif line.strip() and not line.startswith("#"):
                    name, backend, digest = line.split()
                    record.setdefault(key, {})[(name, backend)] = digest
    return record


def write_hashes(record):
    lines = ["# SHA-256 of each golden frame's RGB pixels, per back end, under the key of what changes\n",
             "# them (GL_VERSION | GL_RENDERER | the CPU features llvmpipe is held to | the CPU vendor).\n",
             "# Written by golden.py regen (which keeps only its own key) and golden.py record-hashes.\n"]
    for key in sorted(record, key=str):
        lines.append(f"key: {key}\n")
        for (name, backend), digest in sorted(record[key].items()):
            lines.append(f"{name} {backend} {digest}\n")
    with open(HASHES, "w") as f:
        f.writelines(lines)


def hashes_of(rows, out, backends):
    return {(r.golden_name, b): pixel_hash(os.path.join(out, r.render_name(b))) for r in rows for b in backends}


def compare_with_goldens(rows, out, backend, label):
    """Prints one line per frame; returns (failures, worst stats)."""
    failures, worst = 0, None
    for r in rows:
        golden = os.path.join(HERE, r.golden_name)
        frame = os.path.join(out, r.render_name(backend))
        if not os.path.exists(golden):
            print(f"FAIL {r.golden_name}: no golden (manifest line {r.line}); run golden.py regen")
            failures += 1
            continue
        a, b = load_rgb(golden), load_rgb(frame)
        s = frame_stats(a, b)
        ok = within_tolerance(s)
        print(f"{'ok  ' if ok else 'FAIL'} {label}{r.render_name(backend)}: {describe(s)}")
        if not ok:
            diff = frame.replace(".png", "_diff.png")
            write_diff(a, b, diff)
            print(f"     tolerance: {describe_tolerance()}; diff image: {diff}")
            failures += 1
        worst = s if worst is None else {
            "psnr": min(worst["psnr"], s["psnr"]), "p999": max(worst["p999"], s["p999"]),
            "blob": max(worst["blob"], s["blob"]), "max_abs": max(worst["max_abs"], s["max_abs"]),
            "changed": max(worst["changed"], s["changed"])}
    return failures, worst


def compare_with_record(rows, out, backend, key, label=""):
    """Exact pixels under a recorded key: (failures, None); an unknown key: (0, note line)."""
    recorded = read_hashes().get(key)
    if recorded is None:
        return 0, (f"note {label}frame hashes: none recorded for '{key}' (another Mesa or CPU "
                   f"class); add them with golden.py record-hashes once the frames pass")
    failures = 0
    for r in rows:
        want = recorded.get((r.golden_name, backend))
        got = pixel_hash(os.path.join(out, r.render_name(backend)))
        if want != got:
            failures += 1
            print(f"FAIL {label}{r.render_name(backend)}: pixels differ from the hash record of this "
                  f"renderer ({(want or 'none')[:12]} recorded, {got[:12]} now): the same Mesa on the "
                  f"same CPU class renders the same bits, so the picture changed; if meant, "
                  f"tests/golden/golden.py regen --runner build/intro-headless")
    return failures, None


def check(args):
    rows = read_manifest()
    render(args.runner, args.backend, rows, args.out)
    failures, _ = compare_with_goldens(rows, args.out, args.backend, "")
    key = renderer_key(args.runner)
    hash_failures, note = compare_with_record(rows, args.out, args.backend, key)
    failures += hash_failures
    if note and args.exact_as:
        # No record for this renderer: the exact reference is the reference runner's render.
        reference = args.out + "-reference"
        render(args.exact_as, args.backend, rows, reference)
        for r in rows:
            a = load_rgb(os.path.join(reference, r.render_name(args.backend)))
            b = load_rgb(os.path.join(args.out, r.render_name(args.backend)))
            if not np.array_equal(a, b):
                failures += 1
                print(f"FAIL {r.render_name(args.backend)}: differs from {args.exact_as}'s frame "
                      f"({describe(frame_stats(a, b))})")
        note += f"; compared exactly with {os.path.basename(args.exact_as)}'s frames instead"
    if note:
        print(note)
    print(f"golden {args.backend}: {len(rows) - failures} of {len(rows)} frames match"
          + ("" if note else ", hash record kept"))
    return 1 if failures else 0


def backends(args):
    rows = read_manifest()
    if args.frames:  # the frames golden_egl and golden_osmesa rendered (a CTest fixture)
        egl, osmesa = args.frames
    else:
        egl = osmesa = args.out
        render(args.runner, "egl", rows, args.out)
        render(args.runner, "osmesa", rows, args.out)
    failures = 0
    for r in rows:
        a = load_rgb(os.path.join(egl, r.render_name("egl")))
        b = load_rgb(os.path.join(osmesa, r.render_name("osmesa")))
        s = frame_stats(a, b)
        ok = within_tolerance(s)
        print(f"{'ok  ' if ok else 'FAIL'} {r.scene} {r.size} t={r.time:.3f}: EGL vs OSMesa {describe(s)}")
        failures += not ok
    return 1 if failures else 0


def variants(args):
    """The goldens under each emulated CPU: within TOLERANCE, and bit-exact to the record under
    a recorded key (the hash record may not warn on a correct build under any of them)."""
    rows = read_manifest()
    runs = [(name, extra, ()) for name, extra in VARIANTS]
    if args.qemu_cpu:
        qemu = "qemu-x86_64"
        if subprocess.run(["sh", "-c", f"command -v {qemu}"], stdout=subprocess.DEVNULL).returncode:
            sys.exit(f"FAIL: --qemu-cpu {args.qemu_cpu}: {qemu} not found (Debian's qemu-user)")
        runs.append((f"qemu-{args.qemu_cpu}", {}, (qemu, "-cpu", args.qemu_cpu)))
    failures, summary = 0, []
    for name, extra, wrapper in runs:
        env = dict(os.environ, **extra)
        chosen = [r for r in rows if not wrapper or (r.scene, r.time) in QEMU_ROWS]
        out = os.path.join(args.out, name)
        render(args.runner, "egl", chosen, out, env=env, wrapper=wrapper)
        bad, worst = compare_with_goldens(chosen, out, "egl", f"[{name}] ")
        # (under qemu the CPU is the emulated model; renderer_key's own run stays native, the
        # renderer strings are the same and it would take minutes under emulation)
        key = renderer_key(args.runner, env, f"qemu -cpu {args.qemu_cpu}" if wrapper else None)
        hash_bad, note = compare_with_record(chosen, out, "egl", key, f"[{name}] ")
        failures += bad + hash_bad
        summary.append(f"{name:26s} {len(chosen):2d} frames, worst {describe(worst)}; hashes: "
                       + ("no record for this renderer (note)" if note else
                          "all equal to the record" if not hash_bad else f"{hash_bad} differ"))
        if note:
            print(note)
    print("variants (against the committed goldens):")
    for line in summary:
        print("  " + line)
    return 1 if failures else 0


# The frames a qemu-user run renders (minutes each under emulation): the robot up close.
QEMU_ROWS = {("robot", 0.0)}


def regen(args):
    rows = read_manifest()
    out = os.path.join(os.path.dirname(os.path.abspath(args.runner)), "golden-regen")
    render(args.runner, "egl", rows, out)
    render(args.runner, "osmesa", rows, out)
    keep = set()
    for r in rows:
        src = os.path.join(out, r.render_name("egl"))
        dst = os.path.join(HERE, r.golden_name)
        Image.open(src).save(dst, optimize=True)
        keep.add(r.golden_name)
        print(f"wrote {os.path.relpath(dst)}")
    for name in os.listdir(HERE):
        if name.endswith(".png") and name not in keep:
            os.remove(os.path.join(HERE, name))
            print(f"removed stale {name}")
    write_hashes({renderer_key(args.runner): hashes_of(rows, out, ("egl", "osmesa"))})
    return 0


def record_hashes(args):
    """This renderer's hashes beside the others', once its frames pass against the goldens."""
    rows = read_manifest()
    out = os.path.join(os.path.dirname(os.path.abspath(args.runner)), "golden-record")
    failures = 0
    for backend in ("egl", "osmesa"):
        render(args.runner, backend, rows, out)
        failures += compare_with_goldens(rows, out, backend, "")[0]
    if failures:
        print("record-hashes: frames outside the tolerance; nothing recorded")
        return 1
    record = read_hashes()
    key = renderer_key(args.runner)
    record[key] = hashes_of(rows, out, ("egl", "osmesa"))
    write_hashes(record)
    print(f"recorded {len(rows)} frames x 2 back ends under '{key}'")
    return 0


def selftest(args):
    """The comparison goes red on a changed frame and stays green on a CPU's last-bit flips."""
    rows = read_manifest()
    a = load_rgb(os.path.join(HERE, rows[0].golden_name))
    h, w = a.shape[:2]
    cases = []
    cases.append(("identical", a.copy(), True))
    flips = a.copy()  # what another CPU does: scattered pixels off by 1, a few edge pixels by 30
    rng = np.random.default_rng(23)
    ys, xs = rng.integers(0, h, 40000), rng.integers(0, w, 40000)
    flips[ys, xs] = np.clip(flips[ys, xs] + 1, 0, 255)
    flips[rng.integers(0, h, 60), rng.integers(0, w, 60)] ^= 0x1f
    cases.append(("last-bit flips", flips, True))
    patch = a.copy()
    patch[h // 3: h // 3 + h // 8, w // 3: w // 3 + w // 8] ^= 0x40  # a region that changed
    cases.append(("changed patch", patch, False))
    glyph = a.copy()
    glyph[h // 2: h // 2 + 12, w // 2: w // 2 + 8] = 255  # a glyph the size of the HUD's
    cases.append(("one glyph", glyph, False))
    cases.append(("shift by 1 level", np.clip(a + 1, 0, 255), False))
    cases.append(("shift by 3 levels", np.clip(a - 3, 0, 255), False))
    moved = np.roll(a, 1, axis=1)  # the whole picture one pixel over (another frame time, say)
    cases.append(("moved one pixel", moved, False))
    ok = True
    for name, b, want_green in cases:
        s = frame_stats(a, b)
        green = within_tolerance(s)
        good = green == want_green
        ok &= good
        print(f"{'ok  ' if good else 'BAD '} {name:18s} {describe(s)} -> {'green' if green else 'red'}")
    return 0 if ok else 1


def compare(args):
    a, b = load_rgb(args.a), load_rgb(args.b)
    s = frame_stats(a, b)
    ok = within_tolerance(s)
    print(f"{'ok' if ok else 'FAIL'}: {args.a} vs {args.b}: {describe(s)} (tolerance: {describe_tolerance()})")
    if not ok and args.diff:
        write_diff(a, b, args.diff)
        print(f"diff image: {args.diff}")
    return 0 if ok else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check")
    c.add_argument("--runner", required=True)
    c.add_argument("--backend", choices=["egl", "osmesa"], required=True)
    c.add_argument("--out", required=True)
    c.add_argument("--exact-as", metavar="REFERENCE_RUNNER",
                   help="pixels must equal the hash record, or where this renderer has none, the "
                        "frames REFERENCE_RUNNER renders (same renderer, other build)")
    b = sub.add_parser("backends")
    b.add_argument("--runner")
    b.add_argument("--out")
    b.add_argument("--frames", nargs=2, metavar=("EGL_DIR", "OSMESA_DIR"),
                   help="compare frames already rendered there instead of rendering")
    v = sub.add_parser("variants")
    v.add_argument("--runner", required=True)
    v.add_argument("--out", required=True)
    v.add_argument("--qemu-cpu", help="also render QEMU_ROWS under qemu-x86_64 -cpu MODEL")
    r = sub.add_parser("regen")
    r.add_argument("--runner", required=True)
    h = sub.add_parser("record-hashes")
    h.add_argument("--runner", required=True)
    sub.add_parser("selftest")
    m = sub.add_parser("compare")
    m.add_argument("a")
    m.add_argument("b")
    m.add_argument("--diff")
    args = p.parse_args()
    return {"check": check, "backends": backends, "variants": variants, "regen": regen,
            "record-hashes": record_hashes, "selftest": selftest, "compare": compare}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
