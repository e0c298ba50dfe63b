#!/usr/bin/python3
"""How much slower than idle this machine runs now, for the tests' time limits (issue 23).

A limit that stands for "hung" is set at least 4 times what the step costs on an idle 2-core
machine, then scaled by this factor, so that a busy machine (other builds, a CPU hog) makes a
test slow, never red. The factor is the largest of: INTRO_TEST_TIME_SCALE (tools/test measures
it once at the start of a run and exports it), the 1-minute load average per CPU now (a load
that arrives during the run), and 1.

    test_time.py            prints the factor measured now (a busy loop's wall time over its CPU
                            time, and the load per CPU), as tools/test exports it
    scaled(seconds)         a limit for the step, in seconds
"""
import os
import sys
import time


def load_per_cpu():
    try:
        with open("/proc/loadavg") as f:
            return float(f.read().split()[0]) / (os.cpu_count() or 1)
    except (OSError, ValueError, IndexError):
        return 1.0


def factor():
    try:
        start = float(os.environ.get("INTRO_TEST_TIME_SCALE", "1"))
    except ValueError:
        start = 1.0
    return max(1.0, start, load_per_cpu())


def scaled(seconds):
    return seconds * factor()


def measure():
    """The share of a CPU one busy thread gets now, as a slowdown: wall time over CPU time of
    a 0.3 s loop, with the load per CPU for a machine whose load is between its peaks."""
    wall, cpu = time.monotonic(), time.process_time()
    x = 0
    while time.process_time() - cpu < 0.3:
        for i in range(10000):
            x += i
    ratio = (time.monotonic() - wall) / max(time.process_time() - cpu, 1e-6)
    return max(1.0, ratio, load_per_cpu())


if __name__ == "__main__":
    print(f"{measure():.2f}")
    sys.exit(0)
