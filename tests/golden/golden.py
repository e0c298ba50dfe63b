#!/usr/bin/python3
"""Golden frames: render every row of manifest.txt headlessly and compare with tests/golden/.

  golden.py check  --runner R --backend egl|osmesa --out DIR [--exact]
                                                               each frame vs its golden + hash record
  golden.py backends --runner R --out DIR                      EGL and OSMesa agree with each other
  golden.py regen  --runner R                                  the one explicit command that rewrites
                                                               goldens and hashes (commit says why)
  golden.py selftest                                           proves the comparison goes red
  golden.py compare A.png B.png [--max-abs N --min-psnr DB]    one pair, for other tests

Goldens are backend independent (one PNG per row, rendered through EGL); both back ends must
match it. hashes.txt records the SHA-256 of each frame's pixels per back end: a mismatch inside
the tolerance is a warning (Mesa changed rounding, say), outside it the test fails anyway.
"""
import argparse
import hashlib
import os
import subprocess
import sys

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
MANIFEST = os.path.join(HERE, "manifest.txt")
HASHES = os.path.join(HERE, "hashes.txt")


class Row:
    def __init__(self, scene, time, size, max_abs, min_psnr, line):
        self.scene, self.time, self.size = scene, float(time), size
        self.max_abs, self.min_psnr, self.line = int(max_abs), float(min_psnr), line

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
            if len(fields) != 5:
                sys.exit(f"{path}:{number}: want 'scene time WxH max_abs min_psnr', got {text!r}")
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
    d = np.abs(a - b)
    mse = float(np.mean(d.astype(np.float64) ** 2))
    psnr = float("inf") if mse == 0 else 10 * np.log10(255.0 ** 2 / mse)
    return int(d.max()), psnr


def within(row_max_abs, row_min_psnr, max_abs, psnr):
    return max_abs <= row_max_abs and psnr >= row_min_psnr


def write_diff(a, b, path):
    if a.shape != b.shape:
        return
    d = np.abs(a - b).max(axis=2)
    scaled = np.clip(d * 8, 0, 255).astype(np.uint8)
    Image.fromarray(scaled, "L").save(path)


def render(runner, backend, rows, out):
    """One runner process per (scene, size): precalc once, all instants."""
    os.makedirs(out, exist_ok=True)
    groups = {}
    for r in rows:
        groups.setdefault((r.scene, r.size), []).append(r)
    for (scene, size), group in groups.items():
        cmd = [runner, "render", "--backend", backend, "--scene", scene, "--size", size, "--out", out,
               "--gl-debug"]  # a GL error or performance warning fails the frame
        for r in group:
            cmd += ["--time", f"{r.time:.3f}"]
        result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if result.returncode != 0:
            sys.exit(f"render failed ({' '.join(cmd)}):\n{result.stderr}")


def read_hashes():
    hashes = {}
    if os.path.exists(HASHES):
        with open(HASHES) as f:
            for line in f:
                if line.strip() and not line.startswith("#"):
                    name, backend, digest = line.split()
                    hashes[(name, backend)] = digest
    return hashes


def check(args):
    rows = read_manifest()
    render(args.runner, args.backend, rows, args.out)
    hashes = read_hashes()
    failures = warnings = 0
    for r in rows:
        golden = os.path.join(HERE, r.golden_name)
        frame = os.path.join(args.out, r.render_name(args.backend))
        if not os.path.exists(golden):
            print(f"FAIL {r.golden_name}: no golden (manifest line {r.line}); run golden.py regen")
            failures += 1
            continue
        a, b = load_rgb(golden), load_rgb(frame)
        max_abs, psnr = difference(a, b)
        ok = within(r.max_abs, r.min_psnr, max_abs, psnr)
        print(f"{'ok  ' if ok else 'FAIL'} {r.render_name(args.backend)}: max abs diff {max_abs}, "
              f"PSNR {psnr:.2f} dB (tolerance: max abs {r.max_abs}, PSNR >= {r.min_psnr})")
        if not ok:
            diff = frame.replace(".png", "_diff.png")
            write_diff(a, b, diff)
            print(f"     diff image: {diff}")
            failures += 1
            continue
        recorded = hashes.get((r.golden_name, args.backend))
        actual = pixel_hash(frame)
        if recorded != actual and args.exact:
            failures += 1
            print(f"FAIL {r.render_name(args.backend)}: --exact: pixels differ from the hash record "
                  f"({(recorded or 'none')[:12]} recorded, {actual[:12]} now)")
        elif recorded != actual:
            warnings += 1
            print(f"WARN {r.render_name(args.backend)}: pixels differ from the hash record "
                  f"({(recorded or 'none')[:12]} recorded, {actual[:12]} now) but within tolerance; "
                  f"refresh with: tests/golden/golden.py regen --runner build/intro-headless")
    print(f"golden {args.backend}: {len(rows) - failures} of {len(rows)} frames match, {warnings} hash warnings")
    return 1 if failures else 0


def backends(args):
    rows = read_manifest()
    render(args.runner, "egl", rows, args.out)
    render(args.runner, "osmesa", rows, args.out)
    failures = 0
    for r in rows:
        a = load_rgb(os.path.join(args.out, r.render_name("egl")))
        b = load_rgb(os.path.join(args.out, r.render_name("osmesa")))
        max_abs, psnr = difference(a, b)
        ok = within(r.max_abs, r.min_psnr, max_abs, psnr)
        print(f"{'ok  ' if ok else 'FAIL'} {r.scene} {r.size} t={r.time:.3f}: EGL vs OSMesa max abs "
              f"diff {max_abs}, PSNR {psnr:.2f} dB")
        failures += not ok
    return 1 if failures else 0


def regen(args):
    rows = read_manifest()
    out = os.path.join(os.path.dirname(os.path.abspath(args.runner)), "golden-regen")
    render(args.runner, "egl", rows, out)
    render(args.runner, "osmesa", rows, out)
    lines = ["# SHA-256 of each golden frame's RGB pixels, per back end. Written by golden.py regen.\n"]
    keep = set()
    for r in rows:
        src = os.path.join(out, r.render_name("egl"))
        dst = os.path.join(HERE, r.golden_name)
        Image.open(src).save(dst, optimize=True)
        keep.add(r.golden_name)
        for backend in ("egl", "osmesa"):
            lines.append(f"{r.golden_name} {backend} {pixel_hash(os.path.join(out, r.render_name(backend)))}\n")
        print(f"wrote {os.path.relpath(dst)}")
    for name in os.listdir(HERE):
        if name.endswith(".png") and name not in keep:
            os.remove(os.path.join(HERE, name))
            print(f"removed stale {name}")
    with open(HASHES, "w") as f:
        f.writelines(lines)
    return 0


def selftest(args):
    """The comparison must go red on a changed frame, and green on the same frame."""
    rows = read_manifest()
    golden = os.path.join(HERE, rows[0].golden_name)
    a = load_rgb(golden)
    same_max, same_psnr = difference(a, a.copy())
    assert within(rows[0].max_abs, rows[0].min_psnr, same_max, same_psnr), "identical frames must pass"
    changed = a.copy()
    h, w = changed.shape[:2]
    changed[h // 3: h // 3 + h // 8, w // 3: w // 3 + w // 8] ^= 0x40  # a patch that changed
    max_abs, psnr = difference(a, changed)
    red = not within(rows[0].max_abs, rows[0].min_psnr, max_abs, psnr)
    print(f"changed frame: max abs diff {max_abs}, PSNR {psnr:.2f} dB -> {'red' if red else 'GREEN (bad)'}")
    brighter = np.clip(a + 3 * rows[0].max_abs, 0, 255)  # a small global shift must go red too
    max_abs, psnr = difference(a, brighter)
    red_shift = not within(rows[0].max_abs, rows[0].min_psnr, max_abs, psnr)
    print(f"shifted frame: max abs diff {max_abs}, PSNR {psnr:.2f} dB -> {'red' if red_shift else 'GREEN (bad)'}")
    return 0 if red and red_shift else 1


def compare(args):
    a, b = load_rgb(args.a), load_rgb(args.b)
    max_abs, psnr = difference(a, b)
    ok = within(args.max_abs, args.min_psnr, max_abs, psnr)
    print(f"{'ok' if ok else 'FAIL'}: {args.a} vs {args.b}: max abs diff {max_abs}, PSNR {psnr:.2f} dB "
          f"(tolerance: max abs {args.max_abs}, PSNR >= {args.min_psnr})")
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
    c.add_argument("--exact", action="store_true",
                   help="fail unless every frame's pixels equal the hash record (same renderer, other build)")
    b = sub.add_parser("backends")
    b.add_argument("--runner", required=True)
    b.add_argument("--out", required=True)
    r = sub.add_parser("regen")
    r.add_argument("--runner", required=True)
    sub.add_parser("selftest")
    m = sub.add_parser("compare")
    m.add_argument("a")
    m.add_argument("b")
    m.add_argument("--max-abs", type=int, default=8)
    m.add_argument("--min-psnr", type=float, default=35)
    m.add_argument("--diff")
    args = p.parse_args()
    return {"check": check, "backends": backends, "regen": regen, "selftest": selftest,
            "compare": compare}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
