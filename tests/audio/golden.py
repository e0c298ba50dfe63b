#!/usr/bin/python3
"""The soundtrack's golden record, like the golden frames: per second of the song, the RMS of
each side and the energy in eight octave bands (63 Hz .. 8 kHz), plus the SHA-256 of the native
render's samples (tests/audio/golden.txt).

  golden.py check --runner R --out DIR    render with `R audio`, compare with the record
  golden.py regen --runner R              the one explicit command that rewrites the record
  golden.py selftest                      the comparison goes red on a changed song

Tolerances: RMS within RMS_TOLERANCE dB, bands within BAND_TOLERANCE dB (anything under
FLOOR_DB counts as FLOOR_DB: silence compares equal). Within them, a SHA-256 that differs from
the record is a warning with the command to refresh it (another compiler or libm may move the
last bits); outside them the test fails and names the worst seconds."""
import argparse
import hashlib
import os
import subprocess
import sys
import wave

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
RECORD = os.path.join(HERE, "golden.txt")
RATE = 44100
BAND_CENTRES = [63, 125, 250, 500, 1000, 2000, 4000, 8000]
RMS_TOLERANCE = 0.5
BAND_TOLERANCE = 1.5
FLOOR_DB = -90.0
REGEN = "tests/audio/golden.py regen --runner build/intro-headless"


def load_wav(path):
    """(samples as int16 array of shape (frames, 2), the raw data bytes)."""
    with wave.open(path) as w:
        if w.getnchannels() != 2 or w.getsampwidth() != 2 or w.getframerate() != RATE:
            raise SystemExit(f"{path}: want 16-bit stereo at {RATE} Hz")
        data = w.readframes(w.getnframes())
    return np.frombuffer(data, dtype="<i2").reshape(-1, 2), data


def db(x):
    return np.maximum(10 * np.log10(np.maximum(x, 1e-30)), FLOOR_DB)


def analyse(pcm):
    """One row per whole second: [rms_left, rms_right, band_1 .. band_8] in dB (full scale = 0)."""
    x = pcm.astype(np.float64) / 32768
    seconds = len(x) // RATE
    freqs = np.fft.rfftfreq(RATE, 1 / RATE)
    edges = [(c / np.sqrt(2), c * np.sqrt(2)) for c in BAND_CENTRES]
    rows = []
    for s in range(seconds):
        seg = x[s * RATE:(s + 1) * RATE]
        rms = db((seg ** 2).mean(axis=0))
        # Band energy of the mid signal, as mean square per sample (Parseval).
        spectrum = np.abs(np.fft.rfft(seg.mean(axis=1))) ** 2 * 2 / RATE ** 2
        bands = [db(spectrum[(freqs >= lo) & (freqs < hi)].sum()) for lo, hi in edges]
        rows.append([float(rms[0]), float(rms[1])] + [float(b) for b in bands])
    return np.array(rows)


def read_record(path=RECORD):
    sha, rows = None, []
    for line in open(path):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("sha256 "):
            sha = line.split()[1]
        else:
            rows.append([float(v) for v in line.split()[1:]])
    return sha, np.array(rows)


def write_record(sha, rows, path=RECORD):
    with open(path, "w") as f:
        f.write("# The soundtrack's golden record (tests/audio/golden.py): per second, RMS left and right,\n"
                "# then the mid signal's energy in octave bands at "
                + ", ".join(str(c) for c in BAND_CENTRES) + " Hz; dB full scale.\n"
                f"# Rewrite it with: {REGEN}\n")
        f.write(f"sha256 {sha}\n")
        for s, row in enumerate(rows):
            f.write(f"{s:2d} " + " ".join(f"{v:6.1f}" for v in row) + "\n")


def compare(rows, record):
    """(ok, lines describing the worst differences)."""
    if rows.shape != record.shape:
        return False, [f"shape {rows.shape} against the record's {record.shape}"]
    diff = np.abs(rows - record)
    limit = np.array([RMS_TOLERANCE] * 2 + [BAND_TOLERANCE] * len(BAND_CENTRES))
    bad = diff > limit
    names = ["rms left", "rms right"] + [f"{c} Hz band" for c in BAND_CENTRES]
    lines = [f"worst: {names[c]} {diff[:, c].max():.2f} dB (second {int(diff[:, c].argmax())}, "
             f"tolerance {limit[c]})" for c in range(len(names))]
    failures = [f"second {s}: {names[c]} {rows[s, c]:.1f} dB, record {record[s, c]:.1f} dB"
                for s, c in zip(*np.nonzero(bad))]
    return not bad.any(), (failures[:12] if failures else []) + lines


def render(runner, out):
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "song.wav")
    r = subprocess.run([runner, "audio", "--out", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode:
        raise SystemExit(f"FAIL: {runner} audio exited {r.returncode}: {r.stderr.strip()}")
    print(r.stderr.strip())
    return path


def check(args):
    pcm, data = load_wav(render(args.runner, args.out))
    sha = hashlib.sha256(data).hexdigest()
    rows = analyse(pcm)
    record_sha, record = read_record()
    ok, lines = compare(rows, record)
    for line in lines:
        print(("     " if ok else "FAIL ") + line)
    if not ok:
        print(f"FAIL: the soundtrack differs from tests/audio/golden.txt beyond the tolerances; if "
              f"the change is meant, refresh with: {REGEN}")
        return 1
    if sha != record_sha:
        print(f"WARNING: the render's SHA-256 {sha[:16]}... differs from the record's "
              f"{(record_sha or '')[:16]}... within the tolerances; refresh with: {REGEN}")
    else:
        print(f"ok   the render is bit-identical to the record (sha256 {sha[:16]}...)")
    print(f"ok   {len(rows)} seconds within RMS {RMS_TOLERANCE} dB and bands {BAND_TOLERANCE} dB of the record")
    return 0


def regen(args):
    out = os.path.join(os.path.dirname(os.path.abspath(args.runner)), "audio-golden-regen")
    pcm, data = load_wav(render(args.runner, out))
    write_record(hashlib.sha256(data).hexdigest(), analyse(pcm))
    print(f"wrote {os.path.relpath(RECORD)}: commit it with a message that says why the sound changed")
    return 0


def selftest(_):
    """The comparison passes on the same sound and fails on a changed one."""
    t = np.arange(3 * RATE) / RATE
    tone = (0.3 * np.sin(2 * np.pi * 220 * t) * 32767).astype(np.int16)
    pcm = np.stack([tone, tone], axis=1)
    record = analyse(pcm)
    failures = 0
    ok, _ = compare(analyse(pcm), record)
    failures += not ok
    print(f"{'ok  ' if ok else 'FAIL'} the same sound matches its record")
    louder = (pcm.astype(np.float64) * 1.2).astype(np.int16)  # +1.6 dB
    ok, lines = compare(analyse(louder), record)
    failures += ok
    print(f"{'ok  ' if not ok else 'FAIL'} 1.6 dB louder is caught: {lines[0]}")
    moved = pcm.copy()
    moved[RATE:2 * RATE] = (0.3 * np.sin(2 * np.pi * 440 * t[:RATE]) * 32767).astype(np.int16)[:, None]
    ok, lines = compare(analyse(moved), record)
    failures += ok
    print(f"{'ok  ' if not ok else 'FAIL'} an octave up for one second is caught: {lines[0]}")
    quiet = pcm.copy()
    quiet[2 * RATE:] //= 64
    ok, lines = compare(analyse(quiet), record)
    failures += ok
    print(f"{'ok  ' if not ok else 'FAIL'} a quieter last second is caught: {lines[0]}")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check")
    c.add_argument("--runner", required=True)
    c.add_argument("--out", required=True)
    r = sub.add_parser("regen")
    r.add_argument("--runner", required=True)
    sub.add_parser("selftest")
    args = parser.parse_args()
    return {"check": check, "regen": regen, "selftest": selftest}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
