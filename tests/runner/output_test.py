#!/usr/bin/python3
"""Where the runner writes (issue 16): atomically in place, and through what is not a file.

A regular file is replaced by a complete new one (temporary file + rename), with the umask's
permissions; a failed write leaves the old file as it was and no temporary file; a symlink stays
a link (its target is replaced); a FIFO or a device is written through (a FIFO is not replaced
by a file, /dev/full gives a one-line error); a video refuses a FIFO (an MP4 needs a seekable
file); out of memory is a message and exit 1, and the folder the run made is removed; SIGINT
during a video's precalc says "interrupted", not "precalc failed".
usage: output_test.py RUNNER"""
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

runner = os.path.abspath(sys.argv[1])
work = tempfile.mkdtemp(prefix="runner-outputs-")
LUT_BYTES = len(b"PF\n64 64\n-1.0\n") + 64 * 64 * 3 * 4  # dump brdf-lut: 64x64 RGB floats
failures = 0


def check(ok, what):
    global failures
    print(f"{'ok  ' if ok else 'FAIL'} {what}")
    failures += not ok
    return ok


def run(args, **kwargs):
    return subprocess.run([runner] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, timeout=test_time.scaled(120), **kwargs)


def one_line(r):
    return len([l for l in r.stderr.splitlines() if l.strip()]) == 1


def leftovers(folder):
    return sorted(n for n in os.listdir(folder) if ".part" in n)


def is_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    return data.startswith(b"PF\n64 64\n") and len(data) == LUT_BYTES


# A regular file: replaced by a new inode, old one intact until then.
path = os.path.join(work, "lut.pfm")
with open(path, "w") as f:
    f.write("old")
before = os.stat(path).st_ino
r = run(["dump", "brdf-lut", "--out", path])
check(r.returncode == 0 and is_pfm(path) and os.stat(path).st_ino != before and not leftovers(work),
      f"a regular file is replaced whole (exit {r.returncode}, new inode, no temporary file)")

# A write that fails (file size limit: EFBIG, as a full disk gives ENOSPC) keeps the old file.
with open(path, "w") as f:
    f.write("old")


def small_file_limit():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a failed write(), not a death by SIGXFSZ
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))


r = run(["dump", "brdf-lut", "--out", path], preexec_fn=small_file_limit)
check(r.returncode == 1 and one_line(r) and "File too large" in r.stderr
      and open(path).read() == "old" and not leftovers(work),
      f"a failed write keeps the old file, no temporary file: exit {r.returncode}: {r.stderr.strip()}")

# The umask's permissions, not mkstemp's 0600.
for mask, mode in ((0o022, 0o644), (0o027, 0o640), (0o077, 0o600)):
    target = os.path.join(work, f"umask-{mask:03o}.pfm")
    r = run(["dump", "brdf-lut", "--out", target], preexec_fn=lambda m=mask: os.umask(m))
    got = stat.S_IMODE(os.stat(target).st_mode) if os.path.exists(target) else None
    check(r.returncode == 0 and got == mode, f"umask {mask:03o} gives mode {mode:03o} (got {got and oct(got)})")

# A symlink stays a symlink; what it points to gets the dump.
target = os.path.join(work, "real.pfm")
link = os.path.join(work, "link.pfm")
open(target, "w").close()
os.symlink("real.pfm", link)
r = run(["dump", "brdf-lut", "--out", link])
check(r.returncode == 0 and os.path.islink(link) and is_pfm(target),
      f"a symlink stays a link and its target is written (exit {r.returncode})")
dangling = os.path.join(work, "dangling.pfm")
os.symlink("nowhere/missing.pfm", dangling)
r = run(["dump", "brdf-lut", "--out", dangling])
check(r.returncode == 2 and one_line(r) and "symlink" in r.stderr and os.path.islink(dangling),
      f"a dangling symlink is refused: exit {r.returncode}: {r.stderr.strip()}")

# A FIFO is written through: the reader gets the whole dump, the FIFO stays a FIFO.
fifo = os.path.join(work, "fifo")
os.mkfifo(fifo)
received = []
reader = threading.Thread(target=lambda: received.append(open(fifo, "rb").read()), daemon=True)
reader.start()
r = run(["dump", "brdf-lut", "--out", fifo])
reader.join(30)
check(r.returncode == 0 and stat.S_ISFIFO(os.lstat(fifo).st_mode) and received
      and len(received[0]) == LUT_BYTES, f"a FIFO is written through and stays a FIFO (exit {r.returncode}, "
      f"{len(received[0]) if received else 0} bytes read)")

# A device: /dev/full says why in one line and is still a device afterwards. As root, a runner
# that renames over its output could replace the machine's /dev/full: use a private node.
full = "/dev/full"
if os.geteuid() == 0:
    full = os.path.join(work, "full")
    os.mknod(full, stat.S_IFCHR | 0o666, os.stat("/dev/full").st_rdev)
r = run(["dump", "brdf-lut", "--out", full])
check(r.returncode == 1 and one_line(r) and full in r.stderr and "No space" in r.stderr
      and stat.S_ISCHR(os.lstat(full).st_mode), f"{full} (like /dev/full): exit {r.returncode}: {r.stderr.strip()}")

# render: a PNG name that is a symlink stays one.
shots = os.path.join(work, "shots")
os.makedirs(shots)
os.symlink("elsewhere.png", os.path.join(shots, "intro_egl_64x36_1.000.png"))
open(os.path.join(shots, "elsewhere.png"), "w").close()
r = run(["render", "--size", "64x36", "--time", "1", "--out", shots])
with open(os.path.join(shots, "elsewhere.png"), "rb") as f:
    png = f.read(8)
check(r.returncode == 0 and os.path.islink(os.path.join(shots, "intro_egl_64x36_1.000.png"))
      and png == b"\x89PNG\r\n\x1a\n" and not leftovers(shots),
      f"render writes through a symlinked PNG name (exit {r.returncode})")

# video: a FIFO cannot take an MP4 (refused before any work); a symlink is followed.
if shutil.which("ffmpeg"):
    video_fifo = os.path.join(work, "video-fifo")
    os.mkfifo(video_fifo)
    r = run(["video", "--size", "64x36", "--fps", "10", "--to", "0.1", "--out", video_fifo])
    check(r.returncode == 2 and one_line(r) and "FIFO" in r.stderr and stat.S_ISFIFO(os.lstat(video_fifo).st_mode),
          f"video refuses a FIFO: exit {r.returncode}: {r.stderr.strip()}")
    real = os.path.join(work, "real.mp4")
    open(real, "w").close()
    video_link = os.path.join(work, "link.mp4")
    os.symlink(real, video_link)
    r = run(["video", "--size", "64x36", "--fps", "10", "--to", "0.1", "--out", video_link])
    check(r.returncode == 0 and os.path.islink(video_link) and os.path.getsize(real) > 0 and not leftovers(work),
          f"video writes through a symlink (exit {r.returncode}, {os.path.getsize(real)} bytes)")

    # SIGINT while the precalc runs: an interruption (128 + 2), not "precalc failed".
    p = subprocess.Popen([runner, "video", "--size", "64x36", "--fps", "10", "--out",
                          os.path.join(work, "interrupted.mp4")], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    # parsing is done, the precalc (about a second idle) is not; both stretch alike on a busy
    # machine (at load 28 an unscaled 0.3 s came before the runner's SIGINT handler)
    time.sleep(test_time.scaled(0.3))
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=test_time.scaled(60))
    check(p.returncode == 130 and "precalc failed" not in err and "interrupted" in err and not leftovers(work),
          f"SIGINT during a video's precalc: exit {p.returncode}: {err.strip()}")
else:
    check(False, "ffmpeg is missing (tools/lib/deps.sh installs it)")

# audio (the WAV of the soundtrack) goes through the same path: a symlink stays a link, a FIFO
# gets the WAV, the umask gives the mode, a failed write keeps the old file, and a place that
# cannot be written is refused (exit 2) before the song renders.
WAV_BYTES = 44 + round(0.05 * 44100) * 4  # --from 0 --to 0.05: 2205 stereo 16-bit frames


def audio(out, **kwargs):
    return run(["audio", "--from", "0", "--to", "0.05", "--out", out], **kwargs)


def is_wav(path):
    with open(path, "rb") as f:
        data = f.read()
    return data[:4] == b"RIFF" and data[8:12] == b"WAVE" and len(data) == WAV_BYTES


sound = os.path.join(work, "sound")
os.makedirs(sound)
wav_target = os.path.join(sound, "real.wav")
open(wav_target, "w").close()
os.symlink("real.wav", os.path.join(sound, "link.wav"))
r = audio(os.path.join(sound, "link.wav"), preexec_fn=lambda: os.umask(0o027))
check(r.returncode == 0 and os.path.islink(os.path.join(sound, "link.wav")) and is_wav(wav_target)
      and stat.S_IMODE(os.stat(wav_target).st_mode) == 0o640 and not leftovers(sound),
      f"audio writes through a symlink, with the umask's mode (exit {r.returncode}: {r.stderr.strip()[-100:]})")
wav_fifo = os.path.join(sound, "fifo.wav")
os.mkfifo(wav_fifo)
received = []
reader = threading.Thread(target=lambda: received.append(open(wav_fifo, "rb").read()), daemon=True)
reader.start()
r = audio(wav_fifo)
reader.join(30)
check(r.returncode == 0 and stat.S_ISFIFO(os.lstat(wav_fifo).st_mode) and received
      and len(received[0]) == WAV_BYTES and not leftovers(sound),
      f"audio writes through a FIFO and it stays a FIFO (exit {r.returncode}, "
      f"{len(received[0]) if received else 0} bytes read)")
old_wav = os.path.join(sound, "old.wav")
with open(old_wav, "w") as f:
    f.write("old")
r = audio(old_wav, preexec_fn=small_file_limit)
errors = [l for l in r.stderr.splitlines() if l.strip() and not l.startswith("audio: the song")]
check(r.returncode == 1 and len(errors) == 1 and "File too large" in r.stderr and open(old_wav).read() == "old" and not leftovers(sound),
      f"audio: a failed write keeps the old file, no temporary file: exit {r.returncode}: {r.stderr.strip()[-100:]}")
for label, out in (("a missing folder", os.path.join(sound, "no", "such.wav")),
                   ("a dangling symlink", os.path.join(sound, "dangling.wav"))):
    if label == "a dangling symlink":
        os.symlink("nowhere/missing.wav", out)
    r = audio(out)
    check(r.returncode == 2 and one_line(r) and "audio:" not in r.stderr,
          f"audio into {label}: refused before the song renders: exit {r.returncode}: {r.stderr.strip()}")

# SIGINT during render's precalc: the run dies by the signal, and the folder it made is gone.
made = os.path.join(work, "made-then-interrupted")
p = subprocess.Popen([runner, "render", "--size", "64x36", "--time", "1", "--out", made],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.time() + test_time.scaled(10)
while not os.path.isdir(made) and time.time() < deadline:
    time.sleep(0.01)
p.send_signal(signal.SIGINT)
p.communicate(timeout=test_time.scaled(60))
check(p.returncode == -signal.SIGINT and not os.path.exists(made),
      f"SIGINT during render's precalc: exit {p.returncode}, folder {'left' if os.path.exists(made) else 'gone'}")

# Out of memory: a message and exit 1 (was an abort, 134), and the folder the run made is gone.
# 1.2 GB of address space: enough for the context and the precalc, not for an 8192x8192 frame.
oom = os.path.join(work, "oom")
r = run(["render", "--size", "8192x8192", "--time", "1", "--out", oom],
        preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS, (1200 << 20, 1200 << 20)))
check(r.returncode == 1 and one_line(r) and "out of" in r.stderr and not os.path.exists(oom),
      f"out of memory: exit {r.returncode}: {r.stderr.strip()[:120]}; folder {'left' if os.path.exists(oom) else 'gone'}")

shutil.rmtree(work, ignore_errors=True)
print(f"{failures} failed")
sys.exit(1 if failures else 0)
