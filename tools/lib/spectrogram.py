#!/usr/bin/python3
"""The picture of the sound, beside build/preview.png: renders the soundtrack with the runner
(build/song.wav) and draws its spectrogram with ffmpeg's showspectrumpic (build/spectrogram.png:
time across, 0 .. 22 kHz up, dBFS in colour).
usage: spectrogram.py RUNNER OUT.png"""
import os
import subprocess
import sys


def main():
    runner, png = sys.argv[1], sys.argv[2]
    wav = os.path.join(os.path.dirname(os.path.abspath(png)), "song.wav")
    r = subprocess.run([runner, "audio", "--out", wav], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode:
        sys.exit(f"spectrogram: {runner} audio failed: {r.stderr.strip()}")
    print(r.stderr.strip())
    r = subprocess.run(["ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-i", wav, "-lavfi",
                        "showspectrumpic=s=1200x512:legend=1:scale=log", png],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode:
        sys.exit(f"spectrogram: ffmpeg failed: {r.stderr.strip()}")
    print(f"spectrogram: {os.path.relpath(png)} (the sound: {os.path.relpath(wav)})")


if __name__ == "__main__":
    main()
