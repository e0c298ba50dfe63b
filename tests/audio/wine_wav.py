#!/usr/bin/python3
"""`intro-test.exe /wav FILE.wav` under Wine writes the exe's own render of the song; it must
match the native render (`intro-headless audio`). The exe's maths is 32-bit x87 at -Os
-ffast-math (and its own sin/exp2/tan), the runner's x86-64 SSE with libm, so samples differ in
their last bits; filters and the reverb carry such differences along without growing them. The
tolerance: the difference signal at least MIN_SNR_DB under the signal, every second's RMS
within RMS_DB and every octave band within BAND_DB. The render time the exe reports is printed
(Wine adds its own start-up to the process, not to that figure).
usage: wine_wav.py BUILD_DIR EXE RUNNER"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "wine"))
from golden import analyse, load_wav, render  # noqa: E402
from wine_fixture import wine_env  # noqa: E402
import test_time  # noqa: E402  (on the path through wine_fixture: limits scaled by the load)

MIN_SNR_DB = 40.0
RMS_DB = 0.1
BAND_DB = 0.5


def main():
    build, exe, runner = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    out = tempfile.mkdtemp(prefix="wine-wav-", dir=build)
    native_path = render(runner, out)
    wine_path = os.path.join(out, "exe.wav")
    t0 = time.time()
    r = subprocess.run(["wine", exe, "/wav", wine_path], env=wine_env(build), timeout=test_time.scaled(300),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    took = time.time() - t0
    if r.returncode != 0 or not os.path.exists(wine_path):
        print(f"FAIL: {os.path.basename(exe)} /wav exited {r.returncode}\n{r.stdout}")
        return 1
    reported = [l for l in r.stdout.splitlines() if l.startswith("wav:")]
    print(f"     {os.path.basename(exe)} /wav under Wine: {reported[0] if reported else 'no report'}; "
          f"the whole process {took:.2f} s")
    native, _ = load_wav(native_path)
    ours, _ = load_wav(wine_path)
    failures = 0

    def check(condition, text):
        nonlocal failures
        print(f"{'ok  ' if condition else 'FAIL'} {text}")
        failures += not condition

    check(len(ours) == len(native), f"{len(ours)} frames, native {len(native)}")
    if len(ours) != len(native):
        return 1
    a, b = native.astype(np.float64), ours.astype(np.float64)
    noise = ((a - b) ** 2).mean()
    snr = 10 * np.log10((a ** 2).mean() / max(noise, 1e-30))
    check(snr >= MIN_SNR_DB, f"difference {snr:.1f} dB under the signal (>= {MIN_SNR_DB}); "
                             f"max |diff| {int(np.abs(a - b).max())} LSB, identical samples "
                             f"{100 * (a == b).mean():.1f} %")
    rows_a, rows_b = analyse(native), analyse(ours)
    d = np.abs(rows_a - rows_b)
    check(d[:, :2].max() <= RMS_DB, f"per-second RMS within {RMS_DB} dB (worst {d[:, :2].max():.3f})")
    check(d[:, 2:].max() <= BAND_DB, f"per-second octave bands within {BAND_DB} dB (worst {d[:, 2:].max():.3f})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
