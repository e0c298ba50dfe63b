#!/usr/bin/python3
"""`intro-test.exe /capture T WxH FILE.bmp` under Wine must match the headless golden of the
same instant. Tolerance: the exe's CPU maths is 32-bit x87 at -Os -ffast-math, the runner's
x86-64 SSE, so camera matrices differ in the last bits; a few pixels along edges may flip.
usage: wine_pixels.py BUILD_DIR EXE T WxH [T WxH ...]
       wine_pixels.py --identical BUILD_DIR PACKED_EXE UNPACKED_EXE T WxH [T WxH ...]
The second form proves the packer changes nothing: both exes' captures must be byte-identical."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "golden"))
from wine_fixture import wine_env  # noqa: E402
import golden  # noqa: E402

MAX_ABS = 64       # pixels beyond this many levels ...
FLIPPED = 1e-4     # ... may be this share of the frame (23 at 640x360): an edge pixel that flips
                   # between a bright worn chamfer and the dark floor differs by up to ~150
MIN_PSNR = 50.0    # ... but the frame as a whole must agree closely (measured: 57-73 dB)


def capture(env, exe, t, size, bmp):
    r = subprocess.run(["wine", exe, "/capture", t, size, bmp], env=env, timeout=300,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0 or not os.path.exists(bmp):
        print(f"FAIL: {os.path.basename(exe)} /capture {t} {size} exited {r.returncode}\n{r.stdout}")
        return False
    return True


def identical(build, packed, unpacked, pairs):
    env = wine_env(build)
    out = tempfile.mkdtemp(prefix="wine-packed-", dir=build)
    failures = 0
    for t, size in zip(pairs[0::2], pairs[1::2]):
        a, b = os.path.join(out, f"packed_{t}.bmp"), os.path.join(out, f"unpacked_{t}.bmp")
        if not (capture(env, packed, t, size, a) and capture(env, unpacked, t, size, b)):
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
    build, exe, pairs = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3:]
    env = wine_env(build)
    out = tempfile.mkdtemp(prefix="wine-pixels-", dir=build)
    failures = 0
    for t, size in zip(pairs[0::2], pairs[1::2]):
        bmp = os.path.join(out, f"capture_{size}_{float(t):.3f}.bmp")
        if not capture(env, exe, t, size, bmp):
            failures += 1
            continue
        reference = os.path.join(HERE, "..", "golden", f"intro_{size}_{float(t):.3f}.png")
        a, b = golden.load_rgb(reference), golden.load_rgb(bmp)
        max_abs, psnr = golden.difference(a, b)
        if a.shape == b.shape:
            beyond = int((abs(a.astype(int) - b.astype(int)).max(axis=2) > MAX_ABS).sum())
            allowed = int(FLIPPED * a.shape[0] * a.shape[1])
        else:
            beyond, allowed = 1, 0
        ok = beyond <= allowed and psnr >= MIN_PSNR
        print(f"{'ok  ' if ok else 'FAIL'} t={t} {size}: Wine capture vs golden: max abs diff {max_abs}, "
              f"{beyond} pixels beyond {MAX_ABS}, PSNR {psnr:.2f} dB (tolerance: at most {allowed} "
              f"pixels beyond {MAX_ABS}, PSNR >= {MIN_PSNR})")
        if not ok:
            golden.write_diff(a, b, bmp.replace(".bmp", "_diff.png"))
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
