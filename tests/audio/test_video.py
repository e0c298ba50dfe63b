#!/usr/bin/python3
"""`intro-headless video` is a complete capture: besides the H.264 picture it carries the
soundtrack of the same span as AAC at 192 kbps, as long as the picture, and no temporary file
stays behind. usage: test_video.py RUNNER OUT_DIR"""
import glob
import json
import os
import shutil
import subprocess
import sys

runner, out = sys.argv[1], sys.argv[2]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
path = os.path.join(out, "span.mp4")
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


r = subprocess.run([runner, "video", "--size", "64x36", "--fps", "10", "--from", "36", "--to", "38",
                    "--out", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
check(r.returncode == 0 and os.path.exists(path), f"video of 36..38 s exits {r.returncode}: {r.stderr.strip()[-200:]}")
probe = subprocess.run(["ffprobe", "-v", "error", "-show_streams", "-of", "json", path],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) if os.path.exists(path) else None
streams = json.loads(probe.stdout)["streams"] if probe and probe.returncode == 0 else []
video = [s for s in streams if s["codec_type"] == "video"]
audio = [s for s in streams if s["codec_type"] == "audio"]
check(len(video) == 1 and video[0]["codec_name"] == "h264", f"one H.264 video stream ({[s['codec_name'] for s in video]})")
check(len(audio) == 1 and audio[0]["codec_name"] == "aac", f"one AAC audio stream ({[s['codec_name'] for s in audio]})")
if audio:
    a = audio[0]
    check(int(a["sample_rate"]) == 44100 and int(a["channels"]) == 2, f"stereo at 44.1 kHz ({a['sample_rate']}, {a['channels']})")
    rate = int(a.get("bit_rate", 0))
    # The encoder aims at 192 kbps; over two seconds its own framing shows as some 10 % more.
    check(160000 <= rate <= 230000, f"about 192 kbps ({rate})")
    check(abs(float(a["duration"]) - 2.0) < 0.1, f"2 s long like the picture ({a['duration']})")
    # The sound of 36..38 s is the groove: clearly not silence.
    pcm = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "s16le", "-ac", "1", "-"],
                         stdout=subprocess.PIPE).stdout
    import numpy as np
    x = np.frombuffer(pcm, dtype="<i2").astype(np.float64) / 32768
    level = 10 * np.log10(max((x ** 2).mean(), 1e-30))
    check(level > -30, f"and it sounds: {level:.1f} dBFS RMS")
left = [p for p in glob.glob(os.path.join(out, "*")) if p != path]
check(not left, f"no temporary files left ({left})")
print("all checks passed" if not failures else f"{failures} checks failed")
sys.exit(1 if failures else 0)
