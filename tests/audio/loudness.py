#!/usr/bin/python3
"""The soundtrack's loudness and hygiene (issue 12, item 7), measured on `intro-headless audio`:
integrated loudness between -16 and -10 LUFS and true peak at most -0.5 dBFS (ffmpeg's ebur128,
EBU R 128 / ITU-R BS.1770), no sample at full scale, no DC offset (|mean| < 1e-3 per side),
stereo (the side signal L-R at least 30 dB above nothing: left is not right), the length of the
timeline, and no silent second (RMS under -60 dBFS) after the first.
usage: loudness.py --runner R --out DIR  |  loudness.py --wav FILE.wav"""
import argparse
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from golden import RATE, load_wav, render  # noqa: E402

LUFS_RANGE = (-16.0, -10.0)
TRUE_PEAK_MAX = -0.5
DC_MAX = 1e-3
SIDE_MIN_DB = -30.0
SILENT_DB = -60.0
SECONDS = 80


def ebur128(path):
    r = subprocess.run(["ffmpeg", "-hide_banner", "-nostats", "-i", path, "-af", "ebur128=peak=true",
                        "-f", "null", "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    summary = r.stderr[r.stderr.rfind("Summary:"):]
    integrated = float(re.search(r"I:\s+(-?[\d.]+) LUFS", summary).group(1))
    peak = float(re.search(r"Peak:\s+(-?[\d.]+|-inf) dBFS", summary).group(1))
    lra = float(re.search(r"LRA:\s+(-?[\d.]+) LU", summary).group(1))
    return integrated, peak, lra


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runner")
    parser.add_argument("--out")
    parser.add_argument("--wav")
    args = parser.parse_args()
    path = args.wav or render(args.runner, args.out)
    pcm, _ = load_wav(path)
    failures = 0

    def check(condition, text):
        nonlocal failures
        print(f"{'ok  ' if condition else 'FAIL'} {text}")
        failures += not condition

    integrated, peak, lra = ebur128(path)
    check(LUFS_RANGE[0] <= integrated <= LUFS_RANGE[1],
          f"integrated loudness {integrated} LUFS in [{LUFS_RANGE[0]}, {LUFS_RANGE[1]}] (loudness range {lra} LU)")
    check(peak <= TRUE_PEAK_MAX, f"true peak {peak} dBFS <= {TRUE_PEAK_MAX}")
    x = pcm.astype(np.float64) / 32768
    full = int((np.abs(pcm.astype(np.int32)) >= 32767).sum())
    check(full == 0, f"no sample at full scale ({full})")
    mean = x.mean(axis=0)
    check(bool((np.abs(mean) < DC_MAX).all()), f"DC offset {mean[0]:.2e} {mean[1]:.2e} under {DC_MAX}")
    side = 10 * np.log10(((x[:, 0] - x[:, 1]) ** 2).mean() / ((x[:, 0] + x[:, 1]) ** 2).mean())
    check(side >= SIDE_MIN_DB, f"stereo: side against mid {side:.1f} dB >= {SIDE_MIN_DB}")
    check(len(pcm) == SECONDS * RATE, f"{len(pcm)} frames = {SECONDS} s")
    rms = [10 * np.log10(max((x[s * RATE:(s + 1) * RATE] ** 2).mean(), 1e-30)) for s in range(len(x) // RATE)]
    silent = [s for s in range(1, len(rms)) if rms[s] < SILENT_DB]
    check(not silent, f"no silent second after the first (quietest: {min(rms[1:]):.1f} dBFS at second "
                      f"{1 + int(np.argmin(rms[1:]))}){': silent ' + str(silent) if silent else ''}")
    print("all checks passed" if not failures else f"{failures} checks failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
