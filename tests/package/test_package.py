#!/usr/bin/env python3
"""Tests of `intro-headless video` and tools/package (issue 8). Standard library only.

    test_package.py CASE --runner BUILD/intro-headless --source ROOT --work DIR

CASE is one of: capture, bad_args, no_ffmpeg, interrupt, package, package_video, safety.
Each case works in its own folder under --work and prints what it measured.
"""
import argparse
import glob
import json
import math
import os
import shutil
import signal
import struct
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

# The capture must match the headless render of the same instant at least this well. Losses:
# BT.709 RGB -> YUV 4:2:0 (chroma at half resolution: coloured edges blur; at 320x180 that alone
# costs the detailed scenes mean abs ~2.3, PSNR ~34.5 dB) and H.264 at CRF 18 (together, on the
# 80 s timeline's t = 40 s: mean abs 3.5, PSNR 32.2 dB; on the first lit scene: 1.1, 42.1 dB).
MIN_PSNR_DB = 30.0
MAX_MEAN_ABS = 6.0   # mean |capture - render| over all RGB samples, 0..255 scale

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def run(command, **kwargs):
    kwargs.setdefault("stdout", subprocess.PIPE)
    kwargs.setdefault("stderr", subprocess.PIPE)
    return subprocess.run(command, text=True, **kwargs)


def ffprobe(path):
    result = run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                  "-show_entries", "stream=nb_read_frames,duration,width,height,pix_fmt,codec_name"
                  ":format=duration", "-of", "json", path])
    if result.returncode != 0:
        raise RuntimeError("ffprobe failed: " + result.stderr)
    data = json.loads(result.stdout)
    return data["streams"][0], data["format"]


def decode_rgb(path, frame=None):
    """RGB24 bytes of one frame of `path` (a video, with BT.709 limited range, or an image)."""
    if frame is None:
        vf = "format=rgb24"
    else:
        vf = "select=eq(n\\,%d),scale=in_color_matrix=bt709:in_range=tv,format=rgb24" % frame
    result = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-vf", vf, "-frames:v", "1",
                             "-f", "rawvideo", "-"], stdout=subprocess.PIPE)
    if result.returncode != 0:
        raise RuntimeError("ffmpeg could not decode " + path)
    return result.stdout


def compare(a, b):
    """(mean absolute difference, PSNR in dB) of two equal-sized RGB24 buffers."""
    if len(a) != len(b) or not a:
        raise RuntimeError("image sizes differ: %d vs %d bytes" % (len(a), len(b)))
    total = 0
    squares = 0
    for x, y in zip(a, b):
        d = x - y
        total += abs(d)
        squares += d * d
    mse = squares / len(a)
    psnr = float("inf") if mse == 0 else 10 * math.log10(255 * 255 / mse)
    return total / len(a), psnr


def render_png(runner, size, t, out_dir):
    result = run([runner, "render", "--size", size, "--time", "%.6f" % t, "--out", out_dir])
    if result.returncode != 0:
        raise RuntimeError("render failed: " + result.stderr)
    return result.stdout.strip().splitlines()[-1]


def leftovers(folder):
    return sorted(glob.glob(os.path.join(folder, "*.part")))


# ---- cases --------------------------------------------------------------------------------------

def stdev(data):
    mean = sum(data) / len(data)
    return math.sqrt(sum((x - mean) ** 2 for x in data) / len(data))


def pick_middle(args, work):
    """An instant with detail for the capture's middle frame (a black one would prove little)."""
    info = run([args.runner, "info"])
    duration = json.loads(info.stdout)["duration"]
    best = None
    for share in (0.5, 0.25, 0.75, 0.1, 0.9):
        t = round(min(max(duration * share, 1.0), duration - 1.0) * 30) / 30
        detail = stdev(decode_rgb(render_png(args.runner, "160x90", t, os.path.join(work, "scan"))))
        print("  candidate t = %.3f: stdev %.1f" % (t, detail))
        if best is None or detail > best[1]:
            best = (t, detail)
        if detail > 20:
            break
    if best[1] == 0:
        print("  note: every candidate renders flat; the comparison below is weak")
    return best[0]


def case_capture(args, work):
    """2 s at 320x180, 30 fps: 60 frames, 2.0 s, the middle frame matches the render of its instant."""
    middle = pick_middle(args, work)
    start = middle - 1.0
    out = os.path.join(work, "capture.mp4")
    result = run([args.runner, "video", "--size", "320x180", "--fps", "30", "--from", "%.6f" % start,
                  "--to", "%.6f" % (start + 2.0), "--out", out])
    if not check(result.returncode == 0, "capture exit %d: %s" % (result.returncode, result.stderr)):
        return
    check("frame 60/60" in result.stderr, "no final progress line in stderr: %r" % result.stderr)
    check(not leftovers(work), "temporary files left: %s" % leftovers(work))
    stream, fmt = ffprobe(out)
    print("ffprobe:", stream, fmt)
    check(stream["codec_name"] == "h264", "codec %s, want h264" % stream["codec_name"])
    check(stream["pix_fmt"] == "yuv420p", "pix_fmt %s, want yuv420p" % stream["pix_fmt"])
    check((stream["width"], stream["height"]) == (320, 180), "size %sx%s" % (stream["width"], stream["height"]))
    check(int(stream["nb_read_frames"]) == 60, "%s frames, want 60" % stream["nb_read_frames"])
    check(abs(float(fmt["duration"]) - 2.0) < 1e-3, "duration %s s, want 2.0" % fmt["duration"])

    # Frame 30 shows start + 30 / 30 = the middle instant.
    captured = decode_rgb(out, 30)
    renders = {}
    for t in (middle - 1 / 30, middle, middle + 1 / 30):
        renders[t] = decode_rgb(render_png(args.runner, "320x180", t, os.path.join(work, "ref")))
    mean_abs, psnr = compare(captured, renders[middle])
    print("middle frame vs render(%.4f): mean abs %.3f, PSNR %.2f dB (bounds: mean abs <= %.1f, "
          "PSNR >= %.1f dB)" % (middle, mean_abs, psnr, MAX_MEAN_ABS, MIN_PSNR_DB))
    # For diagnosis: what 4:2:0 alone costs this image (lossless H.264 of the render).
    png = render_png(args.runner, "320x180", middle, os.path.join(work, "ref"))
    floor = os.path.join(work, "subsampling-only.mp4")
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", png, "-vf",
                    "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p", "-c:v", "libx264",
                    "-qp", "0", "-colorspace", "bt709", "-color_range", "tv", floor], check=True)
    floor_abs, floor_psnr = compare(decode_rgb(floor, 0), renders[middle])
    print("  4:2:0 alone (lossless H.264): mean abs %.3f, PSNR %.2f dB" % (floor_abs, floor_psnr))
    check(psnr >= MIN_PSNR_DB, "PSNR %.2f dB < %.1f dB" % (psnr, MIN_PSNR_DB))
    check(mean_abs <= MAX_MEAN_ABS, "mean abs difference %.3f > %.1f" % (mean_abs, MAX_MEAN_ABS))
    # Timing: where the neighbouring instants look different from the middle by more than the
    # encoding error, the capture must be closest to the middle (no off-by-one frame time).
    for t in (middle - 1 / 30, middle + 1 / 30):
        _, neighbour_psnr = compare(captured, renders[t])
        _, motion_psnr = compare(renders[middle], renders[t])
        print("  vs render(%.4f): PSNR %.2f dB (middle render vs it: %.2f dB)" % (t, neighbour_psnr, motion_psnr))
        if motion_psnr < psnr - 3:
            check(neighbour_psnr < psnr, "frame 30 matches t=%.4f better than t=%.4f" % (t, middle))


def case_bad_args(args, work):
    """Bad command lines: a message on stderr, exit 2, nothing written."""
    blocker = os.path.join(work, "a-file")
    open(blocker, "w").close()
    good = ["--size", "320x180", "--fps", "30", "--from", "0", "--to", "1"]
    out = os.path.join(work, "x.mp4")
    cases = {
        "fps 0": ["--size", "320x180", "--fps", "0", "--out", out],
        "from > to": ["--size", "320x180", "--fps", "30", "--from", "1.5", "--to", "0.5", "--out", out],
        "folder missing": good + ["--out", os.path.join(work, "no-such-folder", "x.mp4")],
        "parent is a file": good + ["--out", os.path.join(blocker, "x.mp4")],
        "out is a folder": good + ["--out", work],
        "missing --out": good,
        "missing --size": ["--fps", "30", "--out", out],
        "missing --fps": ["--size", "320x180", "--out", out],
        "odd size": ["--size", "321x180", "--fps", "30", "--out", out],
        "negative fps": ["--size", "320x180", "--fps", "-5", "--out", out],
        "unknown option": good + ["--out", out, "--frames", "3"],
    }
    if os.geteuid() != 0:  # root writes into read-only folders anyway
        locked = os.path.join(work, "locked")
        os.makedirs(locked, exist_ok=True)
        os.chmod(locked, 0o555)
        cases["read-only folder"] = good + ["--out", os.path.join(locked, "x.mp4")]
    for name, options in cases.items():
        result = run([args.runner, "video"] + options)
        message = result.stderr.strip()
        print("%-18s exit %d: %s" % (name, result.returncode, message))
        check(result.returncode == 2, "%s: exit %d, want 2" % (name, result.returncode))
        check(message.startswith("intro-headless:"), "%s: no message on stderr" % name)
    check(not os.path.exists(out), "a bad command line wrote %s" % out)
    check(not leftovers(work), "temporary files left: %s" % leftovers(work))


def case_no_ffmpeg(args, work):
    """PATH without ffmpeg: exit 3 and how to install it; no file or temp file left."""
    empty = os.path.join(work, "empty-bin")
    os.makedirs(empty, exist_ok=True)
    out = os.path.join(work, "x.mp4")
    result = run([args.runner, "video", "--size", "320x180", "--fps", "30", "--to", "1", "--out", out],
                 env=dict(os.environ, PATH=empty))
    print("exit %d: %s" % (result.returncode, result.stderr.strip()))
    check(result.returncode == 3, "exit %d, want 3" % result.returncode)
    check("apt-get install ffmpeg" in result.stderr, "no install hint in %r" % result.stderr)
    check(not os.path.exists(out), "%s exists" % out)
    check(not leftovers(work), "temporary files left: %s" % leftovers(work))

    # An ffmpeg that fails at once: exit 1, and again nothing left behind.
    broken = os.path.join(work, "broken-bin")
    os.makedirs(broken, exist_ok=True)
    with open(os.path.join(broken, "ffmpeg"), "w") as f:
        f.write("#!/bin/sh\necho 'broken ffmpeg' >&2\nexit 1\n")
    os.chmod(os.path.join(broken, "ffmpeg"), 0o755)
    result = run([args.runner, "video", "--size", "320x180", "--fps", "30", "--to", "1", "--out", out],
                 env=dict(os.environ, PATH=broken + ":" + os.environ.get("PATH", "")))
    print("failing ffmpeg: exit %d: %s" % (result.returncode, result.stderr.strip().splitlines()[-1:]))
    check(result.returncode == 1, "failing ffmpeg: exit %d, want 1" % result.returncode)
    check(not os.path.exists(out), "%s exists after ffmpeg failed" % out)
    check(not leftovers(work), "temporary files left: %s" % leftovers(work))


def processes(matches):
    """Pids of processes whose argv (a list of bytes) `matches` accepts."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/cmdline" % entry, "rb") as f:
                argv = f.read().split(b"\0")
        except OSError:
            continue
        if matches(argv):
            pids.append(int(entry))
    return pids


def ffmpeg_writing(path_prefix):
    """Pids of processes whose command line names a file starting with `path_prefix`."""
    return processes(lambda argv: any(a.startswith(path_prefix.encode()) and a.endswith(b".part")
                                      for a in argv))


def case_interrupt(args, work):
    """SIGINT / SIGTERM during a capture: no file under the final name, no temp file, no ffmpeg."""
    # (signal, to the whole process group as a terminal's Ctrl-C does, or to the runner only)
    for sig, group in ((signal.SIGINT, False), (signal.SIGTERM, False), (signal.SIGINT, True)):
        label = "%s%s" % (signal.Signals(sig).name, " to the process group" if group else "")
        out = os.path.join(work, "interrupted-%d-%d.mp4" % (sig, group))
        log = open(os.path.join(work, "stderr-%d-%d.txt" % (sig, group)), "w+")
        # A long capture (the whole timeline at 1280x720, 60 fps) that is stopped early.
        process = subprocess.Popen([args.runner, "video", "--size", "1280x720", "--fps", "60",
                                    "--out", out], stdout=subprocess.DEVNULL, stderr=log,
                                   start_new_session=True)
        deadline = time.time() + test_time.scaled(60)
        frames = 0
        while time.time() < deadline and process.poll() is None:
            log.seek(0)
            text = log.read()
            marks = [line for line in text.replace("\r", "\n").splitlines() if "video: frame " in line]
            if marks:
                frames = int(marks[-1].split("video: frame ")[1].split("/")[0])
                if frames >= 2:
                    break
            time.sleep(0.05)
        temps = leftovers(work)
        check(process.poll() is None, "capture ended before the signal (exit %s)" % process.poll())
        check(len(temps) == 1, "want one temporary file while capturing, found %s" % temps)
        if group:
            os.killpg(process.pid, sig)
        else:
            process.send_signal(sig)
        code = process.wait(timeout=test_time.scaled(30))
        log.seek(0)
        tail = log.read().replace("\r", "\n").strip().splitlines()[-1:]
        print("%s after %d frames: exit %d, %s" % (label, frames, code, tail))
        check(code == 128 + sig, "exit %d, want %d" % (code, 128 + sig))
        check(not os.path.exists(out), "%s exists after the signal" % out)
        check(not leftovers(work), "temporary files left: %s" % leftovers(work))
        time.sleep(0.2)
        check(not ffmpeg_writing(out), "ffmpeg still running: %s" % ffmpeg_writing(out))


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise RuntimeError(path + " is not a PNG")
    return struct.unpack(">II", head[16:24])


def check_package(args, work, video):
    import re
    import zipfile
    build = os.path.dirname(os.path.abspath(args.runner))
    out = os.path.join(work, "compo")
    command = [os.path.join(args.source, "tools", "package"), "--build", build, "--out", out,
               "--name", "test"]
    if video:
        command += ["--video", "--video-to", "0.25"]
    result = run(command)
    print(result.stderr.strip())
    if not check(result.returncode == 0, "tools/package exit %d" % result.returncode):
        return
    zip_path = os.path.join(work, "test.zip")
    check(result.stdout.strip() == zip_path, "printed %r, want %s" % (result.stdout.strip(), zip_path))
    want = ["test.exe", "test-unpacked.exe", "test.nfo", "test.png"] + (["test-1080p60.mp4"] if video else [])
    check(sorted(os.listdir(out)) == sorted(want + [".tools-package"]),
          "package holds %s, want %s and the marker" % (sorted(os.listdir(out)), sorted(want)))
    check(sorted(os.listdir(work)) == ["compo", "test.zip"], "left beside the package: %s" % os.listdir(work))
    for name, source in (("test.exe", "intro.exe"), ("test-unpacked.exe", "intro-fallback.exe")):
        with open(os.path.join(out, name), "rb") as a, open(os.path.join(build, source), "rb") as b:
            check(a.read() == b.read(), "%s differs from build/%s" % (name, source))
    exe_size = os.path.getsize(os.path.join(out, "test.exe"))
    nfo = open(os.path.join(out, "test.nfo"), "rb").read().decode("ascii")
    sizes = re.findall(r"test\.exe is (\d+) bytes", nfo)
    check(sizes == [str(exe_size)], ".nfo states %s bytes, the exe has %d" % (sizes, exe_size))
    for needle in ("Windows 10", "OpenGL 4.6", "/w", "1280x720", "letterboxed", "16:9",
                   "desktop resolution", "test-unpacked.exe", "ntivirus", "PARTY"):
        check(needle in nfo, ".nfo does not mention %r" % needle)
    # The title, group and credits are the story's (src/animation/story.txt), which the exe's
    # cards show: one owner.
    sys.path.insert(0, os.path.join(args.source, "tools", "lib"))
    import story_text
    story = story_text.read(os.path.join(args.source, "src", "animation", "story.txt"))
    for needle in [story.title, "by " + story.group, story.thanks] + [w for _, w in story.credits]:
        check(needle in nfo, ".nfo does not show the story's %r" % needle)
    check(png_size(os.path.join(out, "test.png")) == (1920, 1080), "screenshot is not 1920x1080")
    if video:
        stream, _ = ffprobe(os.path.join(out, "test-1080p60.mp4"))
        check((stream["width"], stream["height"]) == (1920, 1080), "video is not 1920x1080")
        check(int(stream["nb_read_frames"]) == 15, "video has %s frames, want 15" % stream["nb_read_frames"])
    with zipfile.ZipFile(zip_path) as z:
        check(sorted(z.namelist()) == sorted(want), "zip holds %s" % z.namelist())
        for name in z.namelist():
            with open(os.path.join(out, name), "rb") as f:
                check(z.read(name) == f.read(), "%s in the zip differs from the folder" % name)


def case_package(args, work):
    check_package(args, work, False)
    missing = run([os.path.join(args.source, "tools", "package"), "--build", os.path.join(work, "nope")])
    print("no build folder: exit %d: %s" % (missing.returncode, missing.stderr.strip()))
    check(missing.returncode == 2 and "tools/build" in missing.stderr, "no build: want exit 2 naming tools/build")


def case_package_video(args, work):
    check_package(args, work, True)


# ---- tools/package's safety (issue 16): nothing deleted it did not make, nothing half-written --

FAKE_RUNNER = r"""#!/usr/bin/python3
# A stand-in for intro-headless: FAKE_MODE picks how it behaves (see test_package.py).
import os, signal, sys, time
signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C ends it quietly, as it ends the real runner
mode = os.environ.get("FAKE_MODE", "good")
command = sys.argv[1]
if command == "info":
    if mode == "silent-info": sys.exit(0)
    if mode == "garbage-info": print("<html>not json</html>"); sys.exit(0)
    if mode == "no-duration": print('{"scene": "intro"}'); sys.exit(0)
    print('{"scene": "intro", "duration": 80.0}'); sys.exit(0)
if command == "render":
    out = sys.argv[sys.argv.index("--out") + 1]
    if mode == "fail-render": print("fake: render failed", file=sys.stderr); sys.exit(1)
    if mode == "crash-render": os.kill(os.getpid(), 11)
    if mode == "slow-render":
        os.makedirs(out, exist_ok=True); open(os.path.join(out, "started"), "w").close()
        time.sleep(60)
    os.makedirs(out, exist_ok=True)
    if mode == "silent-render": sys.exit(0)
    path = os.path.join(out, "intro_egl_1920x1080_10.000.png")
    with open(path, "wb") as f: f.write(b"\x89PNG\r\n\x1a\n" + os.environ.get("FAKE_TAG", "").encode())
    print(path); sys.exit(0)
sys.exit(2)
"""


def fake_build(work):
    build = os.path.join(work, "fake-build")
    os.makedirs(build)
    for name, data in (("intro.exe", b"MZ packed"), ("intro-fallback.exe", b"MZ fallback")):
        with open(os.path.join(build, name), "wb") as f:
            f.write(data)
    runner = os.path.join(build, "intro-headless")
    with open(runner, "w") as f:
        f.write(FAKE_RUNNER)
    os.chmod(runner, 0o755)
    return build


def snapshot(folder):
    """Every path under `folder` with its kind and content: what a run must not change."""
    state = {}
    for parent, dirs, files in os.walk(folder):
        for d in dirs:
            state[os.path.relpath(os.path.join(parent, d), folder)] = "dir"
        for f in files:
            path = os.path.join(parent, f)
            with open(path, "rb") as stream:
                state[os.path.relpath(path, folder)] = stream.read()
    return state


def case_safety(args, work):
    """tools/package never deletes what it did not make and never leaves a half-written package."""
    tool = os.path.join(os.path.abspath(args.source), "tools", "package")
    build = fake_build(work)
    home = os.path.join(work, "home")
    os.makedirs(os.path.join(home, "documents"))
    with open(os.path.join(home, "documents", "thesis.txt"), "w") as f:
        f.write("years of work")
    a_file = os.path.join(work, "a-file")
    with open(a_file, "w") as f:
        f.write("keep me")
    env = dict(os.environ, HOME=home)

    def package(*options, mode="good", tag="", cwd=None):
        return run([tool, "--build", build] + list(options), cwd=cwd,
                   env=dict(env, FAKE_MODE=mode, FAKE_TAG=tag))

    # Refusals: exit 2, one line naming the problem, nothing changed anywhere under work/.
    refusals = [
        ("--out . (a folder with files)", ["--out", "."], "not empty"),
        ("--out ~", ["--out", home], "not empty"),
        ("--out the home's documents", ["--out", os.path.join(home, "documents")], "not empty"),
        ("--out a file", ["--out", a_file], "not a folder"),
        ("--out inside a file", ["--out", os.path.join(a_file, "compo")], "does not exist"),
        ("--out under a missing folder", ["--out", os.path.join(work, "no", "such")], "does not exist"),
        ("--name a/b", ["--out", os.path.join(work, "p"), "--name", "a/b"], "--name"),
        ("--name ../escaped", ["--out", os.path.join(work, "p"), "--name", "../escaped"], "--name"),
        ("--name with non-ASCII", ["--out", os.path.join(work, "p"), "--name", "\u00fc nicode"], "--name"),
        ("--name empty", ["--out", os.path.join(work, "p"), "--name", ""], "--name"),
        ("--name -x", ["--out", os.path.join(work, "p"), "--name=-x"], "--name"),
        ("--shot-time nan", ["--out", os.path.join(work, "p"), "--shot-time", "nan"], "finite"),
        ("--video-to inf", ["--out", os.path.join(work, "p"), "--video", "--video-to", "inf"], "finite"),
    ]
    os.symlink(home, os.path.join(work, "link-to-home"))
    refusals.append(("--out a symlink", ["--out", os.path.join(work, "link-to-home")], "symlink"))
    before = snapshot(work)
    for label, options, needle in refusals:
        result = package(*options, cwd=home)
        lines = result.stderr.strip().splitlines()
        print("%-32s exit %d: %s" % (label, result.returncode, result.stderr.strip()[:150]))
        check(result.returncode == 2, "%s: exit %d, want 2" % (label, result.returncode))
        check(len(lines) == 1 and lines[0].startswith("package: ") and needle in lines[0],
              "%s: want one line 'package: ...%s...', got %r" % (label, needle, result.stderr[:300]))
        check(snapshot(work) == before, "%s changed files under %s" % (label, work))

    # A build folder the user cannot write to (the default --out is inside it): root writes
    # anywhere, so as root this runs as nobody.
    locked_build = os.path.join(work, "locked-build")
    shutil.copytree(build, locked_build)
    os.chmod(locked_build, 0o555)
    as_user = (lambda: (os.setgid(65534), os.setuid(65534))) if os.geteuid() == 0 else None
    result = run([tool, "--build", locked_build], env=env, preexec_fn=as_user, cwd="/")
    print("read-only build folder: exit %d: %s" % (result.returncode, result.stderr.strip()[:150]))
    check(result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1 and "not writable" in result.stderr,
          "a read-only build folder: want exit 2 and one line saying it is not writable")
    os.chmod(locked_build, 0o755)

    # A good run, then runs whose steps fail: each leaves the first package exactly as it was.
    out = os.path.join(work, "pkg", "compo")
    os.makedirs(os.path.dirname(out))
    first = package("--out", out, "--name", "demo", tag="first")
    check(first.returncode == 0, "fake good run: exit %d: %s" % (first.returncode, first.stderr))
    good = snapshot(os.path.dirname(out))
    check(sorted(good) == ["compo", "compo/.tools-package", "compo/demo-unpacked.exe", "compo/demo.exe",
                           "compo/demo.nfo", "compo/demo.png", "demo.zip"], "first package: %s" % sorted(good))
    for mode, needle in (("fail-render", "exit status 1"), ("crash-render", "SIGSEGV"),
                         ("silent-render", "did not name"), ("silent-info", "no JSON"),
                         ("garbage-info", "no JSON"), ("no-duration", "no JSON")):
        result = package("--out", out, "--name", "demo", mode=mode, tag="second")
        last = result.stderr.strip().splitlines()[-1:] or [""]
        print("runner %-13s exit %d: %s" % (mode, result.returncode, last[0][:150]))
        check(result.returncode == 1, "%s: exit %d, want 1" % (mode, result.returncode))
        check(needle in last[0] and last[0].startswith("package: "), "%s: last line %r" % (mode, last[0]))
        check("Traceback" not in result.stderr, "%s: a traceback" % mode)
        check(snapshot(os.path.dirname(out)) == good, "%s: the old package changed" % mode)

    # A second good run replaces the package whole (the marker says the files are ours).
    second = package("--out", out, "--name", "demo", tag="second")
    with open(os.path.join(out, "demo.png"), "rb") as f:
        check(second.returncode == 0 and f.read().endswith(b"second"), "second run did not replace the package")
    check(sorted(os.listdir(os.path.dirname(out))) == ["compo", "demo.zip"], "leftovers: %s"
          % os.listdir(os.path.dirname(out)))
    # ... but not a package folder someone added a file to.
    with open(os.path.join(out, "notes.txt"), "w") as f:
        f.write("mine")
    mixed = snapshot(os.path.dirname(out))
    result = package("--out", out, "--name", "demo")
    check(result.returncode == 2 and "notes.txt" in result.stderr and snapshot(os.path.dirname(out)) == mixed,
          "a package folder holding a foreign file: exit %d: %s" % (result.returncode, result.stderr.strip()))
    os.unlink(os.path.join(out, "notes.txt"))
    # ... nor a zip it did not write.
    other = os.path.join(work, "other")
    os.makedirs(other)
    with open(os.path.join(other, "demo.zip"), "w") as f:
        f.write("not ours")
    result = package("--out", os.path.join(other, "compo"), "--name", "demo")
    check(result.returncode == 2 and "demo.zip" in result.stderr and sorted(os.listdir(other)) == ["demo.zip"],
          "a foreign zip: exit %d: %s" % (result.returncode, result.stderr.strip()))

    # Interrupted while the runner works (Ctrl-C to the group, SIGTERM to the tool alone):
    # 128 + N, one message, the old package as it was, no hidden folder, no runner left.
    good = snapshot(os.path.dirname(out))
    for sig, group in ((signal.SIGINT, True), (signal.SIGTERM, False)):
        process = subprocess.Popen([tool, "--build", build, "--out", out, "--name", "demo"],
                                   env=dict(env, FAKE_MODE="slow-render"), stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, start_new_session=True)
        deadline = time.time() + test_time.scaled(30)
        started = []
        while time.time() < deadline and not started:
            started = glob.glob(os.path.join(os.path.dirname(out), ".compo.new-*", ".shot", "started"))
            time.sleep(0.05)
        check(bool(started), "the slow render did not start")
        (os.killpg if group else os.kill)(process.pid, sig)
        _, err = process.communicate(timeout=test_time.scaled(30))
        label = signal.Signals(sig).name
        print("%s: exit %d: %s" % (label, process.returncode, err.strip().splitlines()[-1:]))
        check(process.returncode == 128 + sig, "%s: exit %d, want %d" % (label, process.returncode, 128 + sig))
        check("Traceback" not in err and "interrupted" in err, "%s: stderr %r" % (label, err[-300:]))
        check(snapshot(os.path.dirname(out)) == good, "%s: the package folder changed" % label)
        time.sleep(0.2)
        check(not running(os.path.join(build, "intro-headless")), "%s: the runner is still running" % label)


def running(program):
    """Pids of processes whose command line contains `program`."""
    return processes(lambda argv: program.encode() in argv)


CASES = {"safety": case_safety, "capture": case_capture, "bad_args": case_bad_args, "no_ffmpeg": case_no_ffmpeg,
         "interrupt": case_interrupt, "package": case_package, "package_video": case_package_video}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=sorted(CASES))
    parser.add_argument("--runner", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    work = os.path.join(os.path.abspath(args.work), args.case)
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    try:
        CASES[args.case](args, work)
    except Exception as error:  # a crash is a failure with its reason
        check(False, "%s: %s" % (type(error).__name__, error))
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("ok")


if __name__ == "__main__":
    main()
