#!/usr/bin/python3
"""build/preview.png: a contact sheet of instants of the timeline, rendered headlessly.
usage: preview.py RUNNER OUT.png [T ...]  (default: the story beats `intro-headless info`
lists, in order; six instants spread over the timeline where it lists none)"""
import json
import os
import subprocess
import sys
import tempfile

from PIL import Image, ImageDraw

W, H, COLUMNS = 480, 270, 3


def main():
    runner, out = sys.argv[1], sys.argv[2]
    times = [float(t) for t in sys.argv[3:]]
    labels = {}
    if not times:
        info = json.loads(subprocess.run([runner, "info"], stdout=subprocess.PIPE, check=True, text=True).stdout)
        beats = info.get("beats") or []
        times = [b["time"] for b in beats]
        labels = {b["time"]: b["name"].replace("_", " ") for b in beats}
        if not times:
            times = [round(info["duration"] * (i + 0.5) / 6, 3) for i in range(6)]
    tmp = tempfile.mkdtemp(prefix="preview-")
    cmd = [runner, "render", "--size", f"{W}x{H}", "--out", tmp]
    for t in times:
        cmd += ["--time", f"{t:.3f}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    rows = (len(times) + COLUMNS - 1) // COLUMNS
    sheet = Image.new("RGB", (COLUMNS * W + (COLUMNS + 1) * 4, rows * (H + 18) + 4), (24, 24, 24))
    draw = ImageDraw.Draw(sheet)
    for i, t in enumerate(times):
        x, y = 4 + (i % COLUMNS) * (W + 4), 4 + (i // COLUMNS) * (H + 18)
        sheet.paste(Image.open(os.path.join(tmp, f"intro_egl_{W}x{H}_{t:.3f}.png")), (x, y))
        label = f"t = {t:.1f} s" + (f"  {labels[t]}" if t in labels else "")
        draw.text((x + 2, y + H + 2), label, fill=(220, 220, 220))
    sheet.save(out)
    print(f"preview: {out} ({', '.join(f'{t:.1f}' for t in times)} s)")


if __name__ == "__main__":
    main()
