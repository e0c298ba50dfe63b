#!/usr/bin/python3
"""`intro-headless audio`: the whole song as an 80 s WAV, a span of it (--from/--to) that is
exactly those frames of the whole, another compiled song (--song, from tools/songc --bin) whose
one note starts on the frame its step says, and bad command lines (one line, exit code 2).
usage: test_cli.py RUNNER"""
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from golden import RATE, load_wav  # noqa: E402

runner = sys.argv[1]
out = tempfile.mkdtemp(prefix="audio-cli-")
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


def run(*args):
    return subprocess.run([runner, "audio"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


whole_path = os.path.join(out, "whole.wav")
r = run("--out", whole_path)
check(r.returncode == 0 and r.stdout.strip() == whole_path, f"audio --out writes the file and names it ({r.returncode})")
print("     " + r.stderr.strip())
whole, _ = load_wav(whole_path)
check(len(whole) == 80 * RATE, f"80 s of 16-bit stereo at {RATE} Hz ({len(whole)} frames)")
check(not os.path.exists(whole_path + ".part"), "no partial file left")

span_path = os.path.join(out, "span.wav")
r = run("--from", "36.5", "--to", "38.25", "--out", span_path)
span, _ = load_wav(span_path) if r.returncode == 0 else (np.zeros((0, 2)), b"")
first, last = int(36.5 * RATE), int(38.25 * RATE)
check(len(span) == last - first, f"--from 36.5 --to 38.25 is {last - first} frames ({len(span)})")
check(len(span) == last - first and np.array_equal(span, whole[first:last]), "... and exactly those frames of the whole song")

# Another song: one note on step 4 (beat 1) of a one-bar song; its sound starts on that frame.
song = os.path.join(out, "one.song")
with open(song, "w") as f:
    f.write("song\n  tempo 120 4/4\n  bars 1\ninstrument beep\n  osc1 sine  attack 0  decay 0  sustain 1\n"
            "pattern p\n  . . . . a4 - - - . . . . . . . .\ntrack t beep\n  0: p\n")
binary = os.path.join(out, "one.bin")
c = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "songc"), song, "--bin", binary],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
one_path = os.path.join(out, "one.wav")
r = run("--song", binary, "--out", one_path)
ok = c.returncode == 0 and r.returncode == 0
one, _ = load_wav(one_path) if ok else (np.zeros((0, 2)), b"")
check(ok and len(one) == 2 * RATE, f"--song renders a compiled song: one bar = 2 s ({len(one)} frames)")
if ok:
    loud = np.nonzero(np.abs(one[:, 0].astype(np.int32)) > 100)[0]
    onset = int(loud[0]) if len(loud) else -1
    check(abs(onset - RATE // 2) <= 3, f"its note sounds from beat 1 = frame {RATE // 2} ({onset})")
    period = np.diff(np.nonzero((one[RATE // 2:RATE // 2 + RATE // 4, 0][:-1] < 0) &
                                (one[RATE // 2:RATE // 2 + RATE // 4, 0][1:] >= 0))[0])
    check(len(period) > 10 and abs(RATE / period.mean() - 440) < 2, f"... at 440 Hz ({RATE / period.mean():.1f})")

a_dir = os.path.join(out, "a_dir")
os.makedirs(a_dir)
CASES = [
    (["--from", "10"], 2, "needs --out"),
    (["--from", "12", "--to", "10", "--out", span_path], 2, "is not before"),
    (["--from", "-1", "--out", span_path], 2, "outside the timeline"),
    (["--to", "81", "--out", span_path], 2, "outside the timeline"),
    (["--size", "64x36", "--out", span_path], 2, "unknown option"),
    (["--out"], 2, "needs a value"),
    (["extra", "--out", span_path], 2, "unexpected argument"),
    (["--song", os.path.join(out, "missing.bin"), "--out", span_path], 1, "cannot read"),
    (["--song", song, "--out", span_path], 1, "not a song stream"),
    (["--out", a_dir], 2, "is a folder"),
    # A place that cannot be written is a bad command line, found before the song renders
    # (issue 16: as the other commands; README's exit codes).
    (["--out", os.path.join(out, "no", "such", "dir.wav")], 2, "cannot write"),
]
for args, code, text in CASES:
    r = run(*args)
    lines = [l for l in r.stderr.splitlines() if l.strip() and not l.startswith("audio:")]
    ok = r.returncode == code and text in r.stderr and len(lines) == 1
    check(ok, f"exit {r.returncode} (want {code}): audio {' '.join(os.path.basename(a) for a in args)} -> "
              f"{lines[0] if lines else '(nothing)'}")

print("all checks passed" if not failures else f"{failures} checks failed")
sys.exit(1 if failures else 0)
