#!/usr/bin/python3
"""The exe for real under 32-bit Wine on Xvfb with Mesa:
1. `intro.exe /w` shows the intro: a screenshot a few seconds in is not black and its mean colour
   is within MEAN_BOUND of a headless frame of about the same instant (the exact instant under
   Wine is unknown, so the closest of the headless frames over the first seconds counts);
2. Escape, after focusing the window, quits with exit code 0 within 5 s;
3. with MESA_GL_VERSION_OVERRIDE=3.3 the exe shows its message box; the test presses Return in
   it (xdotool) and expects exit code 1.
usage: wine_e2e.py BUILD_DIR EXE"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wine_fixture import wine_env  # noqa: E402

MEAN_BOUND = 12.0       # per channel, 0..255: the scene's mean colour, not its details
SHOT_AFTER = 6.0        # seconds after the window appears, at the earliest
SHOT_DEADLINE = 60.0    # ... and at the latest
BLACK = 8.0             # a mean colour below this in every channel: black or the loading bar
HEADLESS_SPAN = 15.0    # headless instants 0, 0.5, ... up to this (precalc + start-up vary)


def windows(env, name="intro"):
    r = subprocess.run(["xdotool", "search", "--name", f"^{name}$"], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    return [w for w in r.stdout.split()]


def wait_window(env, proc, timeout=60, count=1):
    t0 = time.time()
    while time.time() - t0 < timeout:
        found = windows(env)
        if len(found) >= count:
            return found
        if proc.poll() is not None:
            sys.exit(f"FAIL: the exe exited with {proc.returncode} before showing a window")
        time.sleep(0.25)
    sys.exit("FAIL: no window named 'intro' appeared")


def wait_exit(proc, timeout):
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        return None


def main():
    build, exe = sys.argv[1], os.path.abspath(sys.argv[2])
    env = wine_env(build)
    out = tempfile.mkdtemp(prefix="wine-e2e-", dir=build)
    runner = os.path.join(build, "intro-headless")

    # 1. It runs and shows the scene.
    proc = subprocess.Popen(["wine", exe, "/w"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    window = wait_window(env, proc)[0]
    # The first seconds show the loading bar on black; precalc time under Wine varies with the
    # machine's load, so look every second from SHOT_AFTER on until the scene shows (or time out).
    shot = os.path.join(out, "shot.png")
    t_window = time.time()
    time.sleep(SHOT_AFTER)
    while True:
        subprocess.run(["import", "-window", window, shot], env=env, check=True)
        image = np.asarray(Image.open(shot).convert("RGB"), dtype=np.float64)
        mean = image.reshape(-1, 3).mean(axis=0)
        if mean.max() >= BLACK or time.time() - t_window > SHOT_DEADLINE:
            break
        time.sleep(1)
    h, w = image.shape[:2]
    print(f"screenshot {w}x{h} {time.time() - t_window:.1f} s after the window appeared: "
          f"mean colour {np.round(mean, 1)}")
    if mean.max() < BLACK:
        proc.kill()
        sys.exit(f"FAIL: the window is still black (or only the loading bar) after {SHOT_DEADLINE} s")
    # 2. Escape quits with exit code 0 (right after the screenshot: the intro must still run).
    subprocess.run(["xdotool", "windowfocus", "--sync", window], env=env, check=True)
    subprocess.run(["xdotool", "key", "Escape"], env=env, check=True)
    t0 = time.time()
    code = wait_exit(proc, 5)
    if code is None:
        proc.kill()
        sys.exit("FAIL: Escape did not quit within 5 s")
    print(f"Escape: exit code {code} after {time.time() - t0:.2f} s")
    if code != 0:
        sys.exit("FAIL: exit code after Escape is not 0")

    info = json.loads(subprocess.run([runner, "info"], stdout=subprocess.PIPE, check=True, text=True).stdout)
    times = [0.5 * i for i in range(int(2 * min(HEADLESS_SPAN, info["duration"])) + 1)]
    cmd = [runner, "render", "--size", f"{w}x{h}", "--out", out]
    for t in times:
        cmd += ["--time", f"{t:.3f}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    best = None
    for t in times:
        frame = np.asarray(Image.open(os.path.join(out, f"intro_egl_{w}x{h}_{t:.3f}.png")).convert("RGB"),
                           dtype=np.float64)
        distance = np.abs(frame.reshape(-1, 3).mean(axis=0) - mean).max()
        if best is None or distance < best[0]:
            best = (distance, t)
    print(f"closest headless frame: t={best[1]:.1f} s, mean colour distance {best[0]:.2f} (bound {MEAN_BOUND})")
    if best[0] > MEAN_BOUND:
        sys.exit("FAIL: the screenshot does not resemble the headless frames")

    # 3. No OpenGL 4.6: message box, exit code 1.
    env33 = dict(env, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330")
    proc = subprocess.Popen(["wine", exe, "/w"], env=env33, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t0 = time.time()
    code = None
    while time.time() - t0 < 60 and code is None:
        # The message box is a second window titled "intro"; Return presses its OK button.
        found = windows(env33)
        if len(found) >= 2:
            time.sleep(0.5)
            for w_id in windows(env33):
                subprocess.run(["xdotool", "windowfocus", "--sync", w_id], env=env33, stderr=subprocess.DEVNULL)
                subprocess.run(["xdotool", "key", "Return"], env=env33, stderr=subprocess.DEVNULL)
        code = wait_exit(proc, 0.5)
    if code is None:
        proc.kill()
        sys.exit("FAIL: with GL 3.3 the exe did not exit after its message box")
    print(f"GL 3.3: exit code {code}")
    if code != 1:
        sys.exit("FAIL: without GL 4.6 the exit code must be 1")
    print("ok")


if __name__ == "__main__":
    main()
