#!/usr/bin/python3
"""No dead holds (issue 14): the whole timeline rendered at FPS frames a second at a small size;
fails when the picture stays (nearly) the same for longer than --max-static seconds, except the
intended black at the very end.

  frozen_frames.py --runner R --out DIR [--fps 10] [--size 160x90] [--max-static 1.0]
                   [--scene NAME --to T] [--expect-frozen]

Two consecutive frames are "the same" when fewer than --changed (a share) of their pixels differ
by more than --level (of 255) in any channel: a ticking readout or film grain does not count as
motion, a slow camera move does. Prints the longest static run and where it is.
--expect-frozen turns the verdict round (the harness must see a frozen span: the test scene's
fixed cameras hold one); --scene and --to pick what is rendered (default the intro, all of it).
Exit status: 0 pass, 1 a frozen run (or the runner failed), 2 bad command line.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np
from PIL import Image


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--runner", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--fps", type=float, default=10)
    p.add_argument("--size", default="160x90")
    p.add_argument("--max-static", type=float, default=1.0)
    p.add_argument("--level", type=int, default=6)
    p.add_argument("--changed", type=float, default=0.005)
    p.add_argument("--backend", default="egl")
    p.add_argument("--scene", default="intro")
    p.add_argument("--to", type=float)
    p.add_argument("--expect-frozen", action="store_true")
    try:
        a = p.parse_args()
    except SystemExit as e:
        return 2 if e.code else 0
    started = time.time()
    info = subprocess.run([a.runner, "info", "--backend", a.backend, "--scene", a.scene],
                          capture_output=True, text=True)
    if info.returncode != 0:
        print("frozen_frames: `%s info` failed: %s" % (a.runner, info.stderr.strip()), file=sys.stderr)
        return 1
    duration = json.loads(info.stdout)["duration"]
    if a.to is not None:
        duration = min(duration, a.to)
    count = int(round(duration * a.fps)) + 1
    times = [min(i / a.fps, duration) for i in range(count)]
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    command = [a.runner, "render", "--backend", a.backend, "--scene", a.scene, "--size", a.size,
               "--out", a.out]
    for t in times:
        command += ["--time", "%.3f" % t]
    rendered = subprocess.run(command, capture_output=True, text=True)
    if rendered.returncode != 0:
        print("frozen_frames: render failed: %s" % rendered.stderr.strip(), file=sys.stderr)
        return 1
    frames = [np.asarray(Image.open(os.path.join(a.out, "%s_%s_%s_%.3f.png" % (a.scene, a.backend, a.size, t))),
                         dtype=np.int16) for t in times]
    black = [int(f.max()) <= 4 for f in frames]
    static = []
    for i in range(1, count):
        diff = np.abs(frames[i] - frames[i - 1]).max(axis=2)
        static.append(float((diff > a.level).mean()) < a.changed)
    # Runs of static steps; the run that reaches the end through black frames is the ending.
    runs, start = [], None
    for i, s in enumerate(static + [False]):
        if s and start is None:
            start = i
        elif not s and start is not None:
            runs.append((start, i))  # steps start..i-1: frames start..i
            start = None
    longest, failed = (0.0, 0, 0), []
    for s, e in runs:
        seconds = (e - s) / a.fps
        ending = e == count - 1 and all(black[s:e + 1])
        if ending:
            print("frozen_frames: intended black at the end from %.1f s" % times[s])
            continue
        if seconds > longest[0]:
            longest = (seconds, s, e)
        if seconds > a.max_static:
            failed.append("%.1f-%.1f s (%.1f s)" % (times[s], times[e], seconds))
    elapsed = time.time() - started
    if longest[0] > 0:
        print("frozen_frames: longest static run %.1f s at %.1f-%.1f s (%d frames at %g fps, %s, "
              "%.0f s)" % (longest[0], times[longest[1]], times[longest[2]], count, a.fps, a.size, elapsed))
    else:
        print("frozen_frames: no two consecutive frames alike (%d frames at %g fps, %s, %.0f s)"
              % (count, a.fps, a.size, elapsed))
    shutil.rmtree(a.out, ignore_errors=True)
    if a.expect_frozen:
        if failed:
            print("frozen_frames: found the frozen span, as expected: %s" % ", ".join(failed))
            return 0
        print("frozen_frames: expected a frozen span and saw none", file=sys.stderr)
        return 1
    if failed:
        print("frozen_frames: the picture holds still for more than %.1f s: %s"
              % (a.max_static, ", ".join(failed)), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
