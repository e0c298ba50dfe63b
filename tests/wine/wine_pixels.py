#!/usr/bin/python3
"""`intro-test.exe /capture T WxH FILE.bmp` under Wine against the headless runner.

    wine_pixels.py BUILD_DIR EXE [--size WxH] [--extra T@WxH ...]
    wine_pixels.py --survey BUILD_DIR EXE [--step S] [--size WxH] [--extra T@WxH ...]
    wine_pixels.py --identical BUILD_DIR PACKED_EXE UNPACKED_EXE T WxH [T WxH ...]

The first form checks one instant per story beat (the beats `intro-headless info` lists, so a
beat added to the story is checked without editing the test), at --size (default 640x360),
plus the --extra instants. Each capture is compared with the frame intro-headless-minified
renders of the same instant at the same size: the same minified shaders the exe carries, so
what differs is the exe's CPU maths (32-bit x87 at -Os -ffast-math in the exe, x86-64 SSE in
the runner: camera and skeleton matrices differ in the last bits, and a few pixels along edges
flip). The tolerance (TOLERANCE below) comes from the distribution --survey measures over the
whole timeline; README states it.

--survey prints that distribution: every S seconds (default 2) plus every beat and the
--extra instants, each frame's max abs difference, PSNR, 99.9th percentile of the absolute
difference and the share of samples off by more than 32 levels, then the worst of each.

The --identical form proves the packer changes nothing: both exes' captures must be
byte-identical."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "golden"))
from wine_fixture import wine_env  # noqa: E402
import golden  # noqa: E402
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

# Measured with --survey (README, "Wine pixels"; build of this commit, llvmpipe, Wine 8): 50
# frames, every 2 s of the timeline plus the beats at 640x360 and six instants at 1920x1080.
#   PSNR             56.8 dB worst (t=64, the legs orbit), median 70.9, best 82.7
#   99.9th pct       at most 1 level: 999 of 1000 samples differ by 0 or 1
#   share over 32    at most 0.0009 % (6 of 691,200 samples): flipped edge pixels
#   max abs          up to 196: one flipped edge pixel can be off by almost the full range, so
#                    max abs bounds nothing and is printed, not checked
# Bounds: PSNR 50 dB (the worst frame's error energy x4.8), p99.9 4 levels (x4), share over 32
# 0.01 % (x11). A real difference (a wrong shader or matrix, a missing pass, a shifted frame
# time) moves all three by orders of magnitude.
TOLERANCE = {"min_psnr": 50.0, "max_p999": 4, "max_share_over_32": 0.0001}
OUTLIER_LEVEL = 32


def stats(a, b):
    """What one frame's difference looks like: max, PSNR, 99.9th percentile, share > 32."""
    if a.shape != b.shape:
        return {"max_abs": 255, "psnr": 0.0, "p999": 255, "share_over_32": 1.0}
    d = np.abs(a.astype(np.int16) - b.astype(np.int16))
    max_abs, psnr = golden.difference(a.astype(np.int16), b.astype(np.int16))
    return {"max_abs": max_abs, "psnr": psnr, "p999": int(np.percentile(d, 99.9)),
            "share_over_32": float(np.mean(d > OUTLIER_LEVEL))}


def within(s):
    return (s["psnr"] >= TOLERANCE["min_psnr"] and s["p999"] <= TOLERANCE["max_p999"]
            and s["share_over_32"] <= TOLERANCE["max_share_over_32"])


def describe(s):
    return "max abs %3d, PSNR %6.2f dB, p99.9 %3d, %.4f %% over %d" % (
        s["max_abs"], s["psnr"], s["p999"], 100 * s["share_over_32"], OUTLIER_LEVEL)


def capture(env, exe, shots):
    """`exe /capture T WxH FILE.bmp ...` for every (t, size, bmp) of shots in one start: one
    precalc and one song for all of them. Returns the set of bmps written."""
    args = []
    for t, size, bmp in shots:
        args += ["%.3f" % t, size, bmp]
    # (a start costs ~15 s idle under Wine, each instant ~2 s at 640x360 and ~6 s at 1080p)
    limit = test_time.scaled(120 + 30 * len(shots))
    try:
        r = subprocess.run(["wine", exe, "/capture", *args], env=env, timeout=limit,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    except subprocess.TimeoutExpired:
        print(f"FAIL: {os.path.basename(exe)} /capture of {len(shots)} instants still running after {limit:.0f} s")
        return set()
    written = {bmp for _, _, bmp in shots if os.path.exists(bmp)}
    if r.returncode != 0 or len(written) != len(shots):
        print(f"FAIL: {os.path.basename(exe)} /capture of {len(shots)} instants exited {r.returncode}, "
              f"{len(written)} written\n{r.stdout}")
    return written if r.returncode == 0 else set()


def beats(runner):
    r = subprocess.run([runner, "info"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=test_time.scaled(120))
    if r.returncode != 0:
        sys.exit(f"FAIL: {runner} info exited {r.returncode}: {r.stderr.strip()}")
    info = json.loads(r.stdout)
    return info["duration"], [(b["name"], float(b["time"])) for b in info["beats"]]


def references(runner, instants, out):
    """{(t, size): RGB array} rendered by the runner, one process per size (precalc once)."""
    frames = {}
    for size in sorted({s for _, s in instants}):
        times = sorted({t for t, s in instants if s == size})
        folder = os.path.join(out, "headless-" + size)
        command = [runner, "render", "--size", size, "--out", folder]
        for t in times:
            command += ["--time", "%.3f" % t]
        r = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           timeout=test_time.scaled(120 + 10 * len(times)))
        if r.returncode != 0:
            sys.exit(f"FAIL: {' '.join(command)} exited {r.returncode}: {r.stderr.strip()}")
        for t, path in zip(times, r.stdout.split()):
            frames[(t, size)] = golden.load_rgb(path)
    return frames


def parse_instants(args):
    size, extra, step, rest = "640x360", [], None, []
    it = iter(args)
    for a in it:
        if a == "--size":
            size = next(it)
        elif a == "--extra":
            t, s = next(it).split("@")
            extra.append((float(t), s))
        elif a == "--step":
            step = float(next(it))
        else:
            rest.append(a)
    return size, extra, step, rest


def compare_all(build, exe, args, survey):
    size, extra, step, rest = parse_instants(args)
    if rest:
        sys.exit("wine_pixels.py: unexpected arguments %s" % rest)
    runner = os.path.join(build, "intro-headless-minified")
    duration, story = beats(runner)
    instants = [(t, size, name) for name, t in story] + [(t, s, "extra") for t, s in extra]
    if survey:
        n = int(duration / (step or 2.0))
        instants += [(round(i * duration / n, 3), size, "survey") for i in range(n + 1)]
    seen, unique = set(), []
    for t, s, name in instants:
        if (t, s) not in seen:
            seen.add((t, s))
            unique.append((t, s, name))
    # The bound must resolve a frame-time error: the first instant's capture against the frame
    # one 30 fps frame later has to fail it (measured: PSNR 25 dB).
    shifted = {} if survey else {s: round(t + 1 / 30 if t + 1 / 30 <= duration else t - 1 / 30, 3)
                                 for t, s, _ in reversed(unique)}
    out = tempfile.mkdtemp(prefix="wine-pixels-", dir=build)
    frames = references(runner, [(t, s) for t, s, _ in unique] + [(t, s) for s, t in shifted.items()], out)
    env = wine_env(build)
    failures, rows = 0, []
    bmps = {(t, s): os.path.join(out, f"capture_{s}_{t:.3f}.bmp") for t, s, _ in unique}
    written = capture(env, exe, [(t, s, bmps[(t, s)]) for t, s, _ in unique])
    for t, s, name in unique:
        bmp = bmps[(t, s)]
        if bmp not in written:
            failures += 1
            continue
        a, b = frames[(t, s)], golden.load_rgb(bmp)
        if s in shifted and abs(shifted[s] - t) < 0.05:
            off = stats(frames[(shifted.pop(s), s)], b)
            print(f"{'FAIL' if within(off) else 'ok  '} t={t:7.3f} {s:>9} the bound fails a frame 1/30 s "
                  f"later: {describe(off)}")
            failures += within(off)
        st = stats(a, b)
        rows.append(st)
        ok = survey or within(st)
        print(f"{'ok  ' if ok else 'FAIL'} t={t:7.3f} {s:>9} {name:<16} Wine capture vs headless: {describe(st)}")
        if not ok:
            golden.write_diff(a.astype(np.int16), b.astype(np.int16), bmp.replace(".bmp", "_diff.png"))
            failures += 1
    if rows:
        worst = {"max_abs": max(r["max_abs"] for r in rows), "psnr": min(r["psnr"] for r in rows),
                 "p999": max(r["p999"] for r in rows), "share_over_32": max(r["share_over_32"] for r in rows)}
        print(f"{len(rows)} frames; worst of each: {describe(worst)}")
        print("tolerance: PSNR >= %.1f dB, p99.9 <= %d, share over %d <= %.3f %%" % (
            TOLERANCE["min_psnr"], TOLERANCE["max_p999"], OUTLIER_LEVEL, 100 * TOLERANCE["max_share_over_32"]))
    if len({name for _, _, name in unique if name not in ("extra", "survey")}) < len(story):
        print("FAIL: not every beat was sampled")
        failures += 1
    if not failures:
        shutil.rmtree(out, ignore_errors=True)  # kept, with diff images, when something failed
    return 1 if failures else 0


def identical(build, packed, unpacked, pairs):
    env = wine_env(build)
    out = tempfile.mkdtemp(prefix="wine-packed-", dir=build)
    failures = 0
    shots = [(float(t), size, t) for t, size in zip(pairs[0::2], pairs[1::2])]
    paths = {t: (os.path.join(out, f"packed_{t}.bmp"), os.path.join(out, f"unpacked_{t}.bmp")) for _, _, t in shots}
    got = (capture(env, packed, [(t, size, paths[name][0]) for t, size, name in shots]) |
           capture(env, unpacked, [(t, size, paths[name][1]) for t, size, name in shots]))
    for t, size in zip(pairs[0::2], pairs[1::2]):
        a, b = paths[t]
        if a not in got or b not in got:
            failures += 1
            continue
        same = open(a, "rb").read() == open(b, "rb").read()
        print(f"{'ok  ' if same else 'FAIL'} t={t} {size}: packed and unpacked captures "
              f"{'byte-identical' if same else 'DIFFER'} ({os.path.getsize(a)} bytes)")
        failures += not same
    return 1 if failures else 0


def main():
    if sys.argv[1] == "--identical":
        return identical(sys.argv[2], os.path.abspath(sys.argv[3]), os.path.abspath(sys.argv[4]), sys.argv[5:])
    if sys.argv[1] == "--survey":
        return compare_all(os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), sys.argv[4:], True)
    return compare_all(os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3:], False)


if __name__ == "__main__":
    sys.exit(main())
