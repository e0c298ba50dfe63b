#!/usr/bin/python3
"""tools/songc: the byte stream it writes (src/audio/song.h) for small songs, its one-line errors
(`songc: FILE:LINE:COL: message`, exit 1) for bad ones, the tempo check against
src/content/tempo.h, --only, and that the intro's own song compiles the same twice.
usage: test_songc.py"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SONGC = os.path.join(ROOT, "tools", "songc")
TEMPO = open(os.path.join(ROOT, "src", "content", "tempo.h")).read()
BPM = int(re.search(r"TEMPO_BPM = (\d+)", TEMPO).group(1))
PARAMS = re.sub(r"//[^\n]*", "", open(os.path.join(ROOT, "src", "audio", "synth_params.h")).read())
INSTRUMENT_PARAMS = len(re.findall(r"X\(\w+, \w+, [^)]+\)", PARAMS.split("#define SONG_PARAMS")[0]))
SONG_PARAMS = len(re.findall(r"X\(\w+, \w+, [^)]+\)", PARAMS.split("#define SONG_PARAMS")[1]))
work = tempfile.mkdtemp(prefix="songc-")
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


def songc(text, *args, name="t.song"):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    r = subprocess.run([sys.executable, SONGC, path] + list(args), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    return r, path


def compile_bin(text):
    out = os.path.join(work, "t.bin")
    r, _ = songc(text, "--bin", out)
    if r.returncode:
        print(r.stderr)
        return None
    return open(out, "rb").read()


HEAD = f"song\n  tempo {BPM} 4/4\n  bars 2\n"
SMALL = HEAD + """  master -3
instrument lead
  osc1 pulse  cutoff 1000  attack 0.01
instrument drum
  note 36
pattern a
  c4 - - . e4@9 . . . x . . . d4+f4 - - -
track one lead
  0: a+2
  cutoff 0:-6 1:6
track two drum
  1: a
"""

# ---- the stream of a small song, byte by byte where it matters ---------------------------------
data = compile_bin(SMALL)
check(data is not None, "a small song compiles")
if data:
    check(list(data[:4]) == [2, 2, 1, 2], f"header: tracks, instruments, patterns, bars = {list(data[:4])}")
    p = 4
    song = data[p:p + SONG_PARAMS]
    p += SONG_PARAMS
    check(song[0] == 200 - 12, f"master -3 dB is byte {200 - 12}: {song[0]}")
    inst = data[p:p + 2 * INSTRUMENT_PARAMS]
    p += 2 * INSTRUMENT_PARAMS
    check(inst[0] == 4 and inst[1] == 3, f"osc1 parameter-major: pulse (4) then the default saw (3): {list(inst[:2])}")
    lengths, counts = data[p:p + 1], data[p + 1:p + 2]
    p += 2
    check(lengths[0] == 16 and counts[0] == 5, f"pattern: 16 steps, 5 events (a chord is two): {lengths[0]}, {counts[0]}")
    e = counts[0]
    deltas, notes, durations, velocities = (list(data[p + k * e:p + (k + 1) * e]) for k in range(4))
    p += 4 * e
    check(deltas == [0, 4, 4, 4, 0], f"step deltas {deltas}")
    check(notes == [60, 64, 255, 62, 65], f"notes (x = 255) {notes}")
    check(durations == [3, 1, 1, 4, 4], f"lengths in steps {durations}")
    check(velocities == [7, 9, 7, 7, 7], f"velocities {velocities}")
    check(list(data[p:p + 4]) == [0, 1, 1, 1], f"track instruments and placement counts {list(data[p:p + 4])}")
    p += 4
    check(list(data[p:p + 8]) == [0, 1, 0, 0, 130, 128, 1, 1],
          f"placements: gaps, patterns, transposes + 128, repeats {list(data[p:p + 8])}")
    p += 8
    check(list(data[p:p + 5]) == [2, 0, 16, 116, 140], f"cutoff curve: count, step deltas, values {list(data[p:p + 5])}")
    p += 5
    check(list(data[p:]) == [0, 0, 0], f"the other curves are empty: {list(data[p:])}")

# The header: the same bytes, and the track names as an enum.
r, path = songc(SMALL, "-o", os.path.join(work, "t.h"))
header = open(os.path.join(work, "t.h")).read() if r.returncode == 0 else ""
check("SONG_TRACK_ONE = 0" in header and "SONG_TRACK_TWO = 1" in header and "SONG_TRACK_COUNT = 2" in header,
      "the header names the tracks")
values = [int(v) for v in re.findall(r"\d+", header.split("{", 1)[1].split("}")[0])] if header else []
check(bytes(values) == data, "the header holds the same bytes as --bin")

# --only keeps the named tracks' notes.
r, _ = songc(SMALL, "--only", "two", "--bin", os.path.join(work, "only.bin"))
only = open(os.path.join(work, "only.bin"), "rb").read() if r.returncode == 0 else b""
check(r.returncode == 0 and len(only) == len(data) - 4, f"--only two drops track one's placement ({len(only)} bytes)")

# ---- errors: one line, FILE:LINE:COL, exit 1 -------------------------------------------------------
BAD = [
    (HEAD.replace(f"tempo {BPM}", f"tempo {BPM + 8}") + "instrument i\ntrack t i\n", 2, 9, "differs from content/tempo.h"),
    (HEAD.replace("4/4", "3/4") + "instrument i\ntrack t i\n", 2, 13, "BEATS_PER_BAR"),
    ("song\n  bars 2\ninstrument i\ntrack t i\n", 1, 1, "must state its tempo"),
    (HEAD + "instrument i\n  cutof 100\ntrack t i\n", 5, 3, "unknown instrument parameter 'cutof'"),
    (HEAD + "instrument i\n  cutoff 100 attack\ntrack t i\n", 5, 14, "has no value"),
    (HEAD + "instrument i\n  attack 60\ntrack t i\n", 5, 10, "out of range"),
    (HEAD + "instrument i\n  osc1 wobble\ntrack t i\n", 5, 8, "unknown waveform"),
    (HEAD + "instrument i\npattern p\n  c4 . .\ntrack t i\n", 5, 9, "has 3 steps, want 16"),
    (HEAD + "instrument i\npattern p\n  c4 h4 .*14\ntrack t i\n", 6, 6, "'h4' is not a note"),
    (HEAD + "instrument i\npattern p\n  . - .*14\ntrack t i\n", 6, 5, "no note sounds here"),
    (HEAD + "instrument i\npattern p\n  c4 . | .*14\ntrack t i\n", 6, 8, "bar line after 2 steps"),
    (HEAD + "instrument i\npattern p\n  c4@x .*15\ntrack t i\n", 6, 3, "velocity"),
    (HEAD + "instrument i\npattern p\n  .*16\ntrack t i\n  0: q\n", 8, 6, "no pattern named 'q'"),
    (HEAD + "instrument i\npattern p\n  .*16\ntrack t i\n  0: p*3\n", 8, 6, "runs past the song's end"),
    (HEAD + "instrument i\npattern p\n  .*16\ntrack t i\n  0: p\n  0: p\n", 9, 6, "already taken"),
    (HEAD + "instrument i\ntrack t nobody\n", 5, 9, "no instrument named 'nobody'"),
    (HEAD + "instrument i\ntrack t i\n  cutoff 0.1:3\n", 6, 10, "not on a sixteenth"),
    (HEAD + "instrument i\ninstrument i\ntrack t i\n", 5, 12, "defined twice"),
    (HEAD + "  duck_source nobody\ninstrument i\ntrack t i\n", 4, 15, "no track named 'nobody'"),
    ("  c4 d4\nsong\n", 1, 3, "before the first block"),
]
for text, line, col, message in BAD:
    r, path = songc(text)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    want = f"songc: {path}:{line}:{col}: "
    ok = r.returncode == 1 and len(lines) == 1 and lines[0].startswith(want) and message in lines[0] \
        and "Traceback" not in r.stderr
    check(ok, f"{message!r}: exit {r.returncode}, {lines[0] if lines else '(nothing)'}")

r = subprocess.run([sys.executable, SONGC], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
check(r.returncode == 2 and "usage" in r.stderr, f"no arguments: usage, exit 2 ({r.returncode})")
r = subprocess.run([sys.executable, SONGC, os.path.join(work, "missing.song")], stdout=subprocess.PIPE,
                   stderr=subprocess.PIPE, text=True)
check(r.returncode == 1 and "cannot read" in r.stderr and "Traceback" not in r.stderr,
      f"a missing file: one line, exit 1 ({r.stderr.strip()})")

# ---- the intro's song ---------------------------------------------------------------------------
intro = os.path.join(ROOT, "src", "audio", "song", "intro.song")
outs = []
for k in range(2):
    out = os.path.join(work, f"intro{k}.bin")
    r = subprocess.run([sys.executable, SONGC, intro, "--bin", out], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    outs.append(open(out, "rb").read() if r.returncode == 0 else None)
check(outs[0] is not None and outs[0] == outs[1], f"the intro's song compiles, the same twice ({len(outs[0] or b'')} bytes)")
if outs[0]:
    check(outs[0][3] == 40, f"40 bars ({outs[0][3]})")

print("all checks passed" if not failures else f"{failures} checks failed")
sys.exit(1 if failures else 0)
