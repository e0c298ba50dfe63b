#!/usr/bin/python3
"""build/intro-edit on Xvfb (Mesa llvmpipe), driven by xdotool like the Wine tests.

  edit_test.py keys   BUILD   End, Home, Right x3 (overlay off): the window shows what
                              `intro-headless render --time 3` renders, within the golden
                              tolerance; Escape exits 0
  edit_test.py shader BUILD   a colour changed in a copy of post.frag shows within 1 s; a syntax
                              error keeps the process and the last good frame, stderr names the
                              file and line; the fix brings the frame back; closing the window
                              (WM_DELETE_WINDOW) exits 0
  edit_test.py song   BUILD   touching the song's text re-renders it (stderr) and the process
                              keeps running; a broken song is a one-line songc error, no reload
  edit_test.py story  BUILD   a beat added to a copy of story.txt: after the reload `]` lands on
                              it; a broken line is a one-line error naming story.txt's line
  edit_test.py cli    BUILD   a missing --shaders folder: one line, exit 2
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests", "golden"))
import golden  # noqa: E402  (the goldens' comparison and tolerance)
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))
import test_time  # noqa: E402  (every wait scaled by the machine's load)

SIZE = "640x360"
START_DEADLINE = 60.0  # precalc on a loaded 2-core machine


def fail(message):
    sys.exit(f"FAIL: {message}")


class Display:
    """A private Xvfb for one test (tests may run side by side)."""

    def __enter__(self):
        number = next(n for n in range(120, 250) if not os.path.exists(f"/tmp/.X11-unix/X{n}")
                      and not os.path.exists(f"/tmp/.X{n}-lock"))
        self.proc = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                     start_new_session=True)
        for _ in range(100):
            if os.path.exists(f"/tmp/.X11-unix/X{number}"):
                break
            time.sleep(0.1)
        else:
            fail("Xvfb did not start")
        self.env = dict(os.environ, DISPLAY=f":{number}", SDL_AUDIODRIVER="dummy",
                        MESA_GL_VERSION_OVERRIDE="4.6", MESA_GLSL_VERSION_OVERRIDE="460")
        return self

    def __exit__(self, *_):
        os.killpg(self.proc.pid, signal.SIGTERM)
        self.proc.wait()


class Edit:
    """intro-edit running on a display; its stderr collected in a file."""

    def __init__(self, build, display, *args, size=SIZE):
        self.env = display.env
        self.err_path = tempfile.mktemp(suffix=".stderr")
        self.err = open(self.err_path, "w")
        self.proc = subprocess.Popen([os.path.join(build, "intro-edit"), "--size", size, *args],
                                     env=self.env, stdout=subprocess.PIPE, stderr=self.err)
        t0 = time.time()
        while "intro-edit: ready" not in self.stderr():
            if self.proc.poll() is not None:
                fail(f"intro-edit exited with {self.proc.returncode} before it was ready:\n{self.stderr()}")
            if time.time() - t0 > test_time.scaled(START_DEADLINE):
                self.proc.kill()
                fail(f"intro-edit was not ready within {test_time.scaled(START_DEADLINE):.0f} s")
            time.sleep(0.2)
        r = subprocess.run(["xdotool", "search", "--name", "^intro-edit$"], env=self.env,
                           stdout=subprocess.PIPE, text=True)
        if not r.stdout.split():
            fail("no window named intro-edit")
        self.window = r.stdout.split()[0]
        print(f"ready after {time.time() - t0:.1f} s")

    def stderr(self):
        with open(self.err_path) as f:
            return f.read()

    def keys(self, *keys):
        subprocess.run(["xdotool", "windowfocus", "--sync", self.window], env=self.env, check=True)
        subprocess.run(["xdotool", "key", "--delay", "50", *keys], env=self.env, check=True)

    def shot(self, settle=0.4):
        """A screenshot of the window, after `settle` seconds (a frame or two at ~10 fps)."""
        time.sleep(test_time.scaled(settle))
        path = tempfile.mktemp(suffix=".png")
        subprocess.run(["import", "-window", self.window, path], env=self.env, check=True)
        image = golden.load_rgb(path)
        os.remove(path)
        return image

    def alive(self, what):
        if self.proc.poll() is not None:
            fail(f"{what}: intro-edit exited with {self.proc.returncode}:\n{self.stderr()}")

    def expect_exit(self, code, timeout, what):
        try:
            got = self.proc.wait(timeout=test_time.scaled(timeout))
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail(f"{what}: intro-edit did not exit within {test_time.scaled(timeout):.0f} s")
        print(f"{what}: exit code {got}")
        if got != code:
            fail(f"{what}: exit code {got}, want {code}\n{self.stderr()}")


def keys(build):
    out = tempfile.mkdtemp()
    subprocess.run([os.path.join(build, "intro-headless"), "render", "--size", SIZE, "--time", "3",
                    "--out", out], check=True, stdout=subprocess.DEVNULL)
    reference = golden.load_rgb(os.path.join(out, f"intro_egl_{SIZE}_3.000.png"))
    shutil.rmtree(out)
    with Display() as display:
        edit = Edit(build, display, "--paused", "--time", "40")
        edit.keys("Tab", "End", "Home", "Right", "Right", "Right")
        image = edit.shot(1.0)
        s = golden.frame_stats(image, reference)
        print(f"after End Home Right x3 against intro-headless --time 3: {golden.describe(s)} "
              f"(the golden tolerance: {golden.describe_tolerance()})")
        if not golden.within_tolerance(s):
            Image.fromarray(image.astype(np.uint8)).save("edit_keys_window.png")
            fail("the window does not show the instant 3 s (edit_keys_window.png)")
        # The comparison can tell instants apart: one more second does not pass as 3 s.
        edit.keys("Right")
        later = edit.shot(1.0)
        s1 = golden.frame_stats(later, reference)
        print(f"one more Right (4 s): {golden.describe(s1)} against 3 s")
        if golden.within_tolerance(s1):
            fail("4 s looks like 3 s: the comparison cannot tell instants apart")
        edit.keys("Escape")
        edit.expect_exit(0, 3, "Escape")


def shader(build):
    folder = tempfile.mkdtemp()
    copy = os.path.join(folder, "shaders")
    shutil.copytree(os.path.join(ROOT, "shaders"), copy)
    # (the look's shaders include ../src/config.h for its switches: the copy keeps that path)
    os.makedirs(os.path.join(folder, "src"))
    shutil.copy(os.path.join(ROOT, "src", "config.h"), os.path.join(folder, "src", "config.h"))
    post = os.path.join(copy, "post.frag")
    with open(post) as f:
        original = f.read()
    output = re.search(r"out\s+vec4\s+(\w+)\s*;", original)
    if not output:
        fail("post.frag declares no `out vec4` (the test changes its colour)")
    closing = original.rstrip().rfind("}")

    def write(text):
        with open(post, "w") as f:
            f.write(text)

    with Display() as display:
        # A small window: the reload is timed, and a frame of llvmpipe on a loaded machine is
        # most of what the time is spent on (the save is seen at the next frame's start, the
        # new shader shows at the end of the one after).
        edit = Edit(build, display, "--shaders", copy, "--paused", "--time", "14", size="320x180")
        edit.keys("Tab")
        before = edit.shot(1.0)
        # A colour: red at full. The program says when the first frame with the new shader was
        # on screen (after glFinish and the swap); the test sees that line within 1 s of its own
        # write (a screenshot through ImageMagick takes most of a second itself here, so it
        # only checks what the window then shows).
        shown_before = edit.stderr().count("was on screen")
        write(original[:closing] + f"    {output.group(1)}.r = 1.0;\n" + original[closing:])
        t0 = time.time()
        while edit.stderr().count("was on screen") == shown_before:
            if time.time() - t0 > test_time.scaled(5):
                fail(f"no frame with the changed post.frag within {test_time.scaled(5):.0f} s\n{edit.stderr()}")
            time.sleep(0.02)
        seen = time.time() - t0
        said = re.findall(r"was on screen (\d+) ms after the save", edit.stderr())[-1]
        red = edit.shot(0)
        print(f"the changed colour was on screen {said} ms after the save (by the program's clock), "
              f"seen by the test {seen:.2f} s after its write; red channel mean "
              f"{before[..., 0].mean():.0f} -> {red[..., 0].mean():.0f}")
        # (1 s on an idle machine; a busy one stretches every frame of llvmpipe)
        if seen > test_time.scaled(1.0) or int(said) > 1000 * test_time.scaled(1.0):
            fail(f"the changed post.frag took more than {test_time.scaled(1.0):.1f} s to show")
        if np.abs(red - before).max() <= 64 or red[..., 0].mean() < 250:
            fail("the screenshot after the reload does not show the changed colour")
        # A syntax error on line 3: the process runs on, the frame stays the last good one.
        lines = original.split("\n")
        write("\n".join(lines[:2] + ["this is not glsl;"] + lines[2:]))
        t0 = time.time()
        while f"post.frag:3:" not in edit.stderr():
            if time.time() - t0 > test_time.scaled(3):
                fail(f"stderr does not name post.frag:3 within {test_time.scaled(3):.0f} s:\n{edit.stderr()}")
            time.sleep(0.1)
        edit.alive("after the syntax error")
        message = [l for l in edit.stderr().splitlines() if "post.frag:3:" in l][0]
        print(f"stderr: {message}")
        kept = edit.shot(0.5)
        d, _ = golden.difference(kept, red)
        print(f"with the error the frame differs from the last good one by at most {d}")
        if d > 2:
            fail("the frame changed with the broken shader (the last good program must keep drawing)")
        # The fix: the original text, the frame as it was.
        shown_before = edit.stderr().count("was on screen")
        write(original)
        t0 = time.time()
        while edit.stderr().count("was on screen") == shown_before:
            if time.time() - t0 > test_time.scaled(5):
                fail(f"no frame with the fixed post.frag within {test_time.scaled(5):.0f} s\n{edit.stderr()}")
            time.sleep(0.02)
        print(f"the fix was on screen {time.time() - t0:.2f} s after the save")
        back = edit.shot(0)
        d, psnr = golden.difference(back, before)
        if d > 2:
            fail(f"the fixed post.frag did not bring the frame back (max abs {d})")
        latencies = re.findall(r"\((\d+) ms to rebuild, (\d+) ms since the save\)", edit.stderr())
        print("reloads (rebuild ms, since the save ms):", latencies)
        close_window(display.env, edit.window)
        edit.expect_exit(0, 3, "closing the window (WM_DELETE_WINDOW)")
    shutil.rmtree(folder)


def close_window(env, window):
    """What a window manager does when the close button is pressed."""
    from Xlib import X, display, protocol
    d = display.Display(env["DISPLAY"])
    protocols, delete = d.intern_atom("WM_PROTOCOLS"), d.intern_atom("WM_DELETE_WINDOW")
    w = d.create_resource_object("window", int(window))
    if delete not in (w.get_wm_protocols() or []):
        fail("the window does not take WM_DELETE_WINDOW")
    event = protocol.event.ClientMessage(window=w, client_type=protocols,
                                         data=(32, [delete, X.CurrentTime, 0, 0, 0]))
    w.send_event(event, event_mask=X.NoEventMask)
    d.flush()
    d.close()


def song(build):
    folder = tempfile.mkdtemp()
    text = os.path.join(folder, "intro.song")
    shutil.copy(os.path.join(ROOT, "src", "audio", "song", "intro.song"), text)
    with open(text) as f:
        original = f.read()
    with Display() as display:
        edit = Edit(build, display, "--song", text, "--time", "20")
        # A broken song first: songc's one line, nothing reloads.
        with open(text, "w") as f:
            f.write("song\n  bogus\n" + original)
        wait_for(edit, "song not reloaded: songc: ", 20)
        line = [l for l in edit.stderr().splitlines() if "song not reloaded" in l][0]
        print(f"stderr: {line}")
        if not re.search(r"songc: .*intro\.song:\d+:\d+: ", line):
            fail("songc's error does not name the file, line and column")
        with open(text, "w") as f:
            f.write(original)
        wait_for(edit, "song re-rendered in", 60)
        edit.alive("after the re-render")
        print("stderr:", [l for l in edit.stderr().splitlines() if "re-rendered" in l][0])
        edit.keys("Escape")
        edit.expect_exit(0, 3, "Escape")
    shutil.rmtree(folder)


def wait_for(edit, text, timeout):
    t0 = time.time()
    while text not in edit.stderr():
        edit.alive(f"waiting for {text!r}")
        if time.time() - t0 > test_time.scaled(timeout):
            fail(f"stderr does not say {text!r} within {test_time.scaled(timeout):.0f} s:\n{edit.stderr()}")
        time.sleep(0.2)


def story(build):
    """A beat added to a copy of story.txt: once the story reloads, `]` from 10 s lands on it
    (11 s) rather than on the next beat of the build's story (orbit_high, 14 s), and the window
    shows what the runner renders at 11 s (the beat moves no key). A broken line is storyc's
    one-line error and leaves the timeline as it was."""
    folder = tempfile.mkdtemp()
    text = os.path.join(folder, "story.txt")
    shutil.copy(os.path.join(ROOT, "src", "animation", "story.txt"), text)
    with open(text) as f:
        original = f.read()

    def with_beat(extra=""):
        """The story with `5:2 beat edit_test_mark` (and `extra` under it) where time allows."""
        lines = original.split("\n")
        for i, line in enumerate(lines):
            m = re.match(r"^(\d+)(?::([\d.]+))?\s", line)
            if m and int(m.group(1)) * 4 + float(m.group(2) or 0) > 22:
                return "\n".join(lines[:i] + ["5:2     beat edit_test_mark" + extra] + lines[i:])
        fail("story.txt has no line after 5:2")
    out = tempfile.mkdtemp()
    subprocess.run([os.path.join(build, "intro-headless"), "render", "--size", SIZE, "--time", "11",
                    "--time", "14", "--out", out], check=True, stdout=subprocess.DEVNULL)
    at = {t: golden.load_rgb(os.path.join(out, f"intro_egl_{SIZE}_{t}.000.png")) for t in (11, 14)}
    shutil.rmtree(out)
    def shows(image, t):
        s = golden.frame_stats(image, at[t])
        print(f"  against {t} s: {golden.describe(s)}")
        return golden.within_tolerance(s)

    with Display() as display:
        edit = Edit(build, display, "--story", text, "--paused", "--time", "10")
        edit.keys("Tab", "bracketright")
        print("`]` from 10 s with the build's story:")
        if not shows(edit.shot(1.0), 14):
            fail("`]` from 10 s does not land on orbit_high (14 s)")
        with open(text, "w") as f:
            # A joint the rig lacks: storyc passes it on, the C++ compiler refuses it at the
            # text's line (storyc's #line), as the build would.
            broken = with_beat("  key\n        bogus_joint  x 1")
            f.write(broken)
        bad_line = broken.split("\n").index("        bogus_joint  x 1") + 1
        wait_for(edit, "story not reloaded: ", 30)
        line = [l for l in edit.stderr().splitlines() if "story not reloaded" in l][-1]
        print(f"stderr: {line}")
        if f"story.txt:{bad_line}:" not in line:
            fail(f"the error does not name story.txt:{bad_line}")
        with open(text, "w") as f:
            f.write(with_beat())
        wait_for(edit, "story reloaded in", 30)
        print("stderr:", [l for l in edit.stderr().splitlines() if "story reloaded in" in l][0])
        edit.keys("Home", "Right", "Right", "Right", "Right", "Right", "Right", "Right", "Right",
                  "Right", "Right", "bracketright")
        print("`]` from 10 s with the reloaded story:")
        if not shows(edit.shot(1.0), 11):
            fail("after the reload `]` from 10 s does not land on the new beat at 11 s")
        edit.keys("Escape")
        edit.expect_exit(0, 3, "Escape")
    shutil.rmtree(folder)


def cli(build):
    missing = os.path.join(tempfile.gettempdir(), "no-such-shaders-folder")
    r = subprocess.run([os.path.join(build, "intro-edit"), "--shaders", missing],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=test_time.scaled(20))
    print(f"exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 2:
        fail(f"a missing --shaders folder exits {r.returncode}, want 2")
    if len(r.stderr.strip().splitlines()) != 1 or missing not in r.stderr:
        fail("want one line naming the folder")


if __name__ == "__main__":
    tests = {"keys": keys, "shader": shader, "song": song, "story": story, "cli": cli}
    if len(sys.argv) != 3 or sys.argv[1] not in tests:
        sys.exit(f"usage: edit_test.py {'|'.join(tests)} BUILD_DIR")
    tests[sys.argv[1]](os.path.abspath(sys.argv[2]))
    print("ok")
