#!/usr/bin/python3
"""The exe for real under 32-bit Wine on Xvfb with Mesa, as a compo machine would meet it:
1. `intro.exe /w` shows the intro: a screenshot a few seconds in is not black and its mean colour
   is within MEAN_BOUND of a headless frame of about the same instant (the exact instant under
   Wine is unknown, so the closest of the headless frames over the first seconds counts);
   Escape, after focusing the window, quits with exit code 0 within 3 s (at once, on a quiet
   machine: 0.1-0.3 s);
2. Alt-F4 quits with 0, and so does closing the window (WM_DELETE_WINDOW, what a window
   manager's close button sends); Wine's WGL trace shows the exe asked for vsync;
3. with MESA_GL_VERSION_OVERRIDE=3.3 the exe shows its message box; the test presses Return in
   it (xdotool) and expects exit code 1;
4. with MESA_GLSL_VERSION_OVERRIDE=450 (a 4.6 context whose compiler rejects `#version 460`:
   a driver refusing the shaders) the exe shows its message box and exits with 1 instead of
   playing 80 s of black; LOG_EXE (intro-test.exe) also writes the driver's info log beside
   itself (Mesa then compiles each stage but refuses to link: "vertex shader lacks `main'");
5. LOG_EXE's log says when the first frames were presented after the clock started: the t = 0
   frame within FIRST_FRAME_BOUND frame intervals (the warm-up frame paid the first-draw costs);
6. FALLBACK_EXE (the ordinary exe of the compo package) shows the scene and Escape quits too.
usage: wine_e2e.py BUILD_DIR EXE LOG_EXE FALLBACK_EXE"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (every wait scaled by the machine's load)
from wine_fixture import wine_env  # noqa: E402

MEAN_BOUND = 12.0       # per channel, 0..255: the scene's mean colour, not its details
SHOT_AFTER = 6.0        # seconds after the window appears, at the earliest
SHOT_DEADLINE = 60.0    # ... and at the latest
BLACK = 8.0             # a mean colour below this in every channel: black or the loading bar
HEADLESS_SPAN = 15.0    # headless instants 0, 0.5, ... up to this (precalc + start-up vary)
CLOSE_RESEND = 0.5      # seconds between close requests (closing_the_window_quits)
CLOSE_BOUND = 5.0       # ... and the exe gone within this many after the first
FIRST_FRAME_BOUND = 1.5 # the first present, in median frame intervals after the clock's start


def windows(env, name="intro"):
    r = subprocess.run(["xdotool", "search", "--name", f"^{name}$"], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    return [w for w in r.stdout.split()]


def wait_window(env, proc, timeout=60, count=1):
    t0 = time.time()
    while time.time() - t0 < test_time.scaled(timeout):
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


def start(env, exe, *args):
    return subprocess.Popen(["wine", exe, *args], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)


def expect_exit(proc, code, timeout, what):
    t0 = time.time()
    timeout = test_time.scaled(timeout)
    got = wait_exit(proc, timeout)
    if got is None:
        proc.kill()
        sys.exit(f"FAIL: {what}: the exe did not exit within {timeout:.1f} s")
    print(f"{what}: exit code {got} after {time.time() - t0:.2f} s")
    if got != code:
        sys.exit(f"FAIL: {what}: exit code {got}, want {code}")


def wait_scene(env, proc, window, shot, first_look=SHOT_AFTER):
    """The first seconds show the loading bar on black; precalc time under Wine varies with the
    machine's load, so look every second from `first_look` on until the scene shows (or time
    out). Returns the screenshot as an array and its mean colour."""
    t_window = time.time()
    time.sleep(first_look)
    while True:
        subprocess.run(["import", "-window", window, shot], env=env, check=True)
        image = np.asarray(Image.open(shot).convert("RGB"), dtype=np.float64)
        mean = image.reshape(-1, 3).mean(axis=0)
        if mean.max() >= BLACK or time.time() - t_window > test_time.scaled(SHOT_DEADLINE):
            break
        time.sleep(1)
    h, w = image.shape[:2]
    print(f"screenshot {w}x{h} {time.time() - t_window:.1f} s after the window appeared: "
          f"mean colour {np.round(mean, 1)}")
    if mean.max() < BLACK:
        proc.kill()
        sys.exit(f"FAIL: the window is still black (or only the loading bar) after {SHOT_DEADLINE} s")
    return image, mean


def shows_the_scene_and_escape_quits(env, build, exe, out):
    runner = os.path.join(build, "intro-headless")
    proc = start(env, exe, "/w")
    window = wait_window(env, proc)[0]
    image, mean = wait_scene(env, proc, window, os.path.join(out, "shot.png"))
    h, w = image.shape[:2]
    # Escape quits with exit code 0 (right after the screenshot: the intro must still run).
    subprocess.run(["xdotool", "windowfocus", "--sync", window], env=env, check=True)
    subprocess.run(["xdotool", "key", "Escape"], env=env, check=True)
    expect_exit(proc, 0, 3, "Escape")

    info = json.loads(subprocess.run([runner, "info"], stdout=subprocess.PIPE, check=True, text=True).stdout)
    # (every 0.25 s through the fade in from black, where the mean colour moves fastest: with the
    # look's brighter room, 0.5 s apart two neighbours there differ by more than 2 MEAN_BOUND)
    span = min(HEADLESS_SPAN, info["duration"])
    times = [0.25 * i for i in range(16)] + [0.5 * i for i in range(8, int(2 * span) + 1)]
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


def alt_f4_quits_and_vsync_was_asked(env, exe):
    """Alt-F4 quits with 0. The same run traces Wine's WGL (WINEDEBUG=+wgl): the exe asked for a
    swap interval of 1 (vsync; AMD's default is off unless asked)."""
    log = tempfile.TemporaryFile(mode="w+")
    proc = subprocess.Popen(["wine", exe, "/w"], env=dict(env, WINEDEBUG="+wgl"),
                            stdout=subprocess.DEVNULL, stderr=log, text=True)
    window = wait_window(env, proc)[0]
    # Playing: the main loop pumps messages every frame. (In precalc they are pumped between
    # stages and texture layers, which on a loaded 2-core machine under Wine can be seconds.)
    wait_scene(env, proc, window, tempfile.mktemp(suffix=".png"), first_look=1)
    subprocess.run(["xdotool", "windowfocus", "--sync", window], env=env, check=True)
    subprocess.run(["xdotool", "key", "alt+F4"], env=env, check=True)
    expect_exit(proc, 0, 3, "Alt-F4")
    log.seek(0)
    calls = [l.strip() for l in log if "wglSwapIntervalEXT" in l]
    print(f"WGL trace: {calls[:2]}")
    if not any(l.endswith("wglSwapIntervalEXT (1)") for l in calls):
        sys.exit("FAIL: the exe did not call wglSwapIntervalEXT(1)")


def closing_the_window_quits(env, exe):
    from Xlib import X, display, protocol
    proc = start(env, exe, "/w")
    window = wait_window(env, proc)[0]
    wait_scene(env, proc, window, tempfile.mktemp(suffix=".png"), first_look=1)
    d = display.Display(env["DISPLAY"])
    protocols, delete = d.intern_atom("WM_PROTOCOLS"), d.intern_atom("WM_DELETE_WINDOW")
    # Wine may map more than one X window named "intro" (the top level and its client area):
    # the close request goes to the one that takes WM_DELETE_WINDOW, as a window manager's would.
    targets = []
    for window_id in windows(env):
        w = d.create_resource_object("window", int(window_id))
        if delete in (w.get_wm_protocols() or []):
            targets.append(w)
    if not targets:
        d.close()
        proc.kill()
        sys.exit("FAIL: no window of the exe takes WM_DELETE_WINDOW")
    # Wine on Xvfb with no window manager drops some close requests: seen needing 1 to 4 sends
    # 0.75 s apart while the exe kept presenting frames and a focused Escape quit it at once.
    # So the request is repeated, as a person clicks the close button again; the exe's answer to
    # WM_CLOSE has no state, so an exe that ignores closing still fails here.
    t0 = time.time()
    sends = 0
    while True:
        for w in targets:
            event = protocol.event.ClientMessage(window=w, client_type=protocols,
                                                 data=(32, [delete, X.CurrentTime, 0, 0, 0]))
            w.send_event(event, event_mask=X.NoEventMask)
        d.flush()
        sends += 1
        if wait_exit(proc, CLOSE_RESEND) is not None or time.time() - t0 > test_time.scaled(CLOSE_BOUND):
            break
    d.close()
    print(f"closing the window: {sends} WM_DELETE_WINDOW request(s)")
    expect_exit(proc, 0, max(0.1, test_time.scaled(CLOSE_BOUND) - (time.time() - t0)) / test_time.factor(), "closing the window (WM_DELETE_WINDOW)")


def message_box_then_exit_1(env, exe, what):
    """The exe's message box is a second window titled "intro" (or the only one when it fails
    before its own window); Return presses its OK button."""
    proc = start(env, exe, "/w")
    t0 = time.time()
    code = None
    boxes_seen = False
    while time.time() - t0 < test_time.scaled(90) and code is None:
        found = windows(env)
        if found:
            time.sleep(0.5)
            for w_id in windows(env):
                subprocess.run(["xdotool", "windowfocus", "--sync", w_id], env=env, stderr=subprocess.DEVNULL)
                subprocess.run(["xdotool", "key", "Return"], env=env, stderr=subprocess.DEVNULL)
                boxes_seen = True
        code = wait_exit(proc, 0.5)
    if code is None:
        proc.kill()
        sys.exit(f"FAIL: {what}: the exe did not exit after its message box")
    print(f"{what}: exit code {code}")
    if code != 1 or not boxes_seen:
        sys.exit(f"FAIL: {what}: want a message box and exit code 1")


def log_of(exe):
    return os.path.splitext(exe)[0] + ".log"


def shader_rejected(env, exe, log_exe):
    env450 = dict(env, MESA_GLSL_VERSION_OVERRIDE="450")
    message_box_then_exit_1(env450, exe, "GLSL 4.50 only (#version 460 rejected)")
    log = log_of(log_exe)
    if os.path.exists(log):
        os.remove(log)
    message_box_then_exit_1(env450, log_exe, "GLSL 4.50 only, the test exe")
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    print(f"{os.path.basename(log)}: {text.strip().splitlines()[:3]}")
    lines = text.strip().splitlines()
    if len(lines) < 2 or not lines[0].endswith("failed:") or not lines[1].strip():
        sys.exit(f"FAIL: {log} does not hold the driver's info log of the rejected program")


def first_frame_on_time(env, log_exe):
    log = log_of(log_exe)
    if os.path.exists(log):
        os.remove(log)
    proc = start(env, log_exe, "/w")
    window = wait_window(env, proc)[0]
    t0 = time.time()
    line = ""
    while time.time() - t0 < test_time.scaled(90) and not line:
        time.sleep(1)
        if os.path.exists(log):
            line = next((l for l in open(log) if l.startswith("presented ms") and l.endswith("\n")), "")
    subprocess.run(["xdotool", "windowfocus", "--sync", window], env=env, check=True)
    subprocess.run(["xdotool", "key", "Escape"], env=env, check=True)
    expect_exit(proc, 0, 3, "Escape (timing run)")
    if not line:
        sys.exit(f"FAIL: {log} has no line of presentation times")
    ms = [int(x) for x in line.split(":", 1)[1].split()]
    interval = statistics.median([b - a for a, b in zip(ms, ms[1:])])
    print(f"first frames presented at {ms} ms after the clock started: the first at "
          f"{ms[0] / interval:.2f} median frame intervals ({interval} ms; bound {FIRST_FRAME_BOUND})")
    if ms[0] > FIRST_FRAME_BOUND * interval:
        sys.exit("FAIL: the t = 0 frame came late: first-draw costs were paid after the clock started")


def main():
    build, exe, log_exe, fallback = sys.argv[1], *(os.path.abspath(a) for a in sys.argv[2:5])
    env = wine_env(build)
    out = tempfile.mkdtemp(prefix="wine-e2e-", dir=build)
    shows_the_scene_and_escape_quits(env, build, exe, out)
    alt_f4_quits_and_vsync_was_asked(env, exe)
    closing_the_window_quits(env, exe)
    message_box_then_exit_1(dict(env, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330"),
                            exe, "GL 3.3")
    shader_rejected(env, exe, log_exe)
    first_frame_on_time(env, log_exe)
    shows_the_scene_and_escape_quits(env, build, fallback, tempfile.mkdtemp(prefix="wine-fallback-", dir=build))
    print("ok")


if __name__ == "__main__":
    main()
