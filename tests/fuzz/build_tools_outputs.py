#!/usr/bin/python3
"""Where tools/storyc and tools/songc write (issue 16: outputs atomic and in place).

Each output (storyc -o, songc -o, songc --bin) is pointed at a symlink, a FIFO with a reader, a
private character device (Linux's null device, made in the test's folder when root: a tool that
renames over it would replace the machine's /dev/null), an existing file with mode 0640, a
folder and a missing folder. The link must stay a link with its target written, the FIFO stay a
FIFO and its reader get the bytes, the device stay a device, the file keep its mode and get the
new bytes, and keep them when a later write fails half way (a full disk: RLIMIT_FSIZE); the folder cases must be one-line refusals (exit 1) that leave the path as it was;
no temporary file may be left; a new file gets the umask's mode.
usage: build_tools_outputs.py SOURCE_DIR"""
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

source = os.path.abspath(sys.argv[1])
work = tempfile.mkdtemp(prefix="build-tools-outputs-")
failures = 0
TOOLS = {
    "storyc -o": lambda out: [os.path.join(source, "tools", "storyc"),
                              os.path.join(source, "src", "animation", "story.txt"), "-o", out],
    "songc -o": lambda out: [os.path.join(source, "tools", "songc"),
                             os.path.join(source, "src", "audio", "song", "intro.song"), "-o", out],
    "songc --bin": lambda out: [os.path.join(source, "tools", "songc"),
                                os.path.join(source, "src", "audio", "song", "intro.song"), "--bin", out],
}


def check(ok, what):
    global failures
    print(f"{'ok  ' if ok else 'FAIL'} {what}")
    failures += not ok


def run(argv, umask=0o022, file_size=None):
    def limits():
        os.umask(umask)
        if file_size:  # a disk that fills up: a write past it fails with EFBIG
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
    return subprocess.run(argv, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=test_time.scaled(120), preexec_fn=limits)


def leftovers(folder):
    return sorted(n for n in os.listdir(folder) if n.endswith((".part", ".tmp")))


for label, argv in TOOLS.items():
    folder = os.path.join(work, label.replace(" ", "_").replace("-", ""))
    os.makedirs(folder)
    # What a good run writes, for comparison.
    reference = os.path.join(folder, "reference")
    r = run(argv(reference), umask=0o027)
    check(r.returncode == 0 and stat.S_IMODE(os.stat(reference).st_mode) == 0o640,
          f"{label}: a new file has the umask's mode 640 (exit {r.returncode}: {r.stderr.strip()[:100]})")
    want = open(reference, "rb").read() if os.path.exists(reference) else b""

    # A symlink stays a link, what it points to gets the output.
    with open(os.path.join(folder, "real"), "wb") as f:
        f.write(b"old")
    os.symlink("real", os.path.join(folder, "link"))
    r = run(argv(os.path.join(folder, "link")))
    check(r.returncode == 0 and os.path.islink(os.path.join(folder, "link"))
          and open(os.path.join(folder, "real"), "rb").read() == want,
          f"{label}: a symlink stays a link and its target is written (exit {r.returncode})")

    # A FIFO is written through and stays a FIFO.
    fifo = os.path.join(folder, "fifo")
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()), daemon=True)
    reader.start()
    r = run(argv(fifo))
    if reader.is_alive():  # nobody opened the FIFO for writing: unblock the reader
        fd = os.open(fifo, os.O_WRONLY | os.O_NONBLOCK)
        os.close(fd)
    reader.join(10)
    check(r.returncode == 0 and stat.S_ISFIFO(os.lstat(fifo).st_mode) and got and got[0] == want,
          f"{label}: a FIFO is written through and stays a FIFO (exit {r.returncode}, "
          f"{len(got[0]) if got else 0} of {len(want)} bytes read)")

    # A character device stays one.
    device = os.path.join(folder, "null")
    if os.geteuid() == 0:
        os.mknod(device, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    else:
        os.symlink("/dev/null", device)
    r = run(argv(device))
    check(r.returncode == 0 and stat.S_ISCHR(os.stat(device).st_mode),
          f"{label}: a character device is written through and stays a device (exit {r.returncode})")

    # An existing file keeps its mode and gets the new bytes.
    existing = os.path.join(folder, "existing")
    with open(existing, "wb") as f:
        f.write(b"old")
    os.chmod(existing, 0o640)
    r = run(argv(existing))
    check(r.returncode == 0 and open(existing, "rb").read() == want
          and stat.S_IMODE(os.stat(existing).st_mode) == 0o640,
          f"{label}: an existing file is replaced whole and keeps its mode (exit {r.returncode})")

    # A write that fails half way (1 kB allowed: the outputs are 2 to 20 kB) keeps the old file.
    r = run(argv(existing), file_size=1024)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    check(r.returncode == 1 and len(lines) == 1 and open(existing, "rb").read() == want,
          f"{label}: a failed write keeps the old file: exit {r.returncode}: {r.stderr.strip()[:120]}")

    # A folder, and a name in a missing folder: one line, exit 1, nothing changed.
    sub = os.path.join(folder, "a-folder")
    os.makedirs(sub)
    for what, out in (("a folder", sub), ("a missing folder", os.path.join(folder, "no", "such"))):
        r = run(argv(out))
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(r.returncode == 1 and len(lines) == 1 and "Traceback" not in r.stderr
              and os.path.isdir(sub) and not os.listdir(sub),
              f"{label}: {what} is refused in one line: exit {r.returncode}: {r.stderr.strip()[:120]}")
    check(not leftovers(folder), f"{label}: no temporary file left ({leftovers(folder)})")

shutil.rmtree(work, ignore_errors=True)
print(f"{failures} failed")
sys.exit(1 if failures else 0)
