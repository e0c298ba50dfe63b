#!/usr/bin/python3
"""The size ledger: where the exe's bytes go. Printed by every tools/build, written to
build/size.txt, compared with the committed tests/size-ledger.txt (the delta is the cost of the
change). `size_ledger.py BUILD --update` rewrites the committed ledger: commit it with the
change that moved the bytes.

Shader figures come from glslmin's sidecar of the ship exe, build/intro-unpacked.shaders.json
(written by CMake's intro_shader_header()): raw = source with includes resolved; embedded = the
text the ship exe carries (minified); compressed = xz -9e raw LZMA1 of the embedded text; packed = the packer's own model
on the same text (`pack --model-only`, data bytes without its few bytes of model config).
Exe figures: sections of the unpacked exe, and the packer's parts of build/intro.exe from its
JSON sidecar (build/intro.exe.pack.json, written by intro_pack() in tools/pack/pack.cmake)."""
import json
import lzma
import os
import re
import subprocess
import sys
import tempfile

import pefile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LEDGER = os.path.join(ROOT, "tests", "size-ledger.txt")


def lzma_raw(data):
    return len(lzma.compress(data, format=lzma.FORMAT_RAW,
                             filters=[{"id": lzma.FILTER_LZMA1, "preset": 9 | lzma.PRESET_EXTREME}]))


def ship_shaders(build):
    """The shader entries of glslmin's sidecar for the ship exe ([] before the first build)."""
    path = os.path.join(build, "intro-unpacked.shaders.json")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return json.load(f)["shaders"]


def packed_size(pack, data):
    """Bytes of `data` under the packer's model, or None without a packer."""
    if not os.path.exists(pack):
        return None
    with tempfile.NamedTemporaryFile(suffix=".bin") as f:
        f.write(data)
        f.flush()
        out = subprocess.run([pack, "--model-only", f.name], stdout=subprocess.PIPE, text=True, check=True).stdout
    return int(re.search(r"compressed (\d+) bytes", out).group(1))


PACK_PARTS = {  # part in the packer's JSON sidecar -> ledger key
    "headers": "pack.headers", "stub_stage1": "pack.stub_stage1", "stub_stage2": "pack.stub_stage2",
    "import_table": "pack.import_table", "code": "pack.code", "data": "pack.data",
    "import_names": "pack.import_names",
}


def pack_figures(build):
    """The packer's JSON sidecar of build/intro.exe, or None before the first pack."""
    path = os.path.join(build, "intro.exe.pack.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def measure(build):
    entries = []  # (key, value)
    exe = os.path.join(build, "intro.exe")
    unpacked = os.path.join(build, "intro-unpacked.exe")
    entries.append(("exe.packed_bytes", os.path.getsize(exe)))
    entries.append(("exe.unpacked_bytes", os.path.getsize(unpacked)))
    pe = pefile.PE(unpacked, fast_load=True)
    kinds = {".text": "code", ".rdata": "rodata", ".data": "data", ".idata": "imports", ".bss": "bss"}
    for s in pe.sections:
        name = s.Name.rstrip(b"\0").decode()
        kind = kinds.get(name, name.strip("."))
        size = s.Misc_VirtualSize if name == ".bss" else s.SizeOfRawData
        entries.append((f"exe.section.{kind}", size))
    with open(unpacked, "rb") as f:
        entries.append(("exe.unpacked_lzma_bytes", lzma_raw(f.read())))
    figures = pack_figures(build)
    if figures:
        for part, key in PACK_PARTS.items():
            entries.append((key, round(figures["parts"][part])))
        entries.append(("pack.stream", figures["stream_bytes"]))
        entries.append(("pack.fixed_cost", figures["fixed_bytes"]))
        entries.append(("pack.padding", figures["parts"]["padding"]))
    pack = os.path.join(build, "pack")
    map_file = os.path.join(build, "intro-unpacked.map")
    kept = open(map_file).read() if os.path.exists(map_file) else ""
    # GNU ld lists the sections --gc-sections dropped first ("Discarded input sections"); what
    # the exe keeps comes after "Linker script and memory map".
    kept = kept[kept.find("Linker script and memory map"):] if kept else ""
    total_raw = total_embedded = 0
    all_text = b""
    for shader in sorted(ship_shaders(build), key=lambda s: s["name"]):
        path, name = shader["name"], shader["identifier"]
        # -fdata-sections gives each string its own .rdata$ section; the map lists those the
        # linker kept. Shaders of the extra scenes (EXTRA_SCENES) are not in the ship exe.
        if kept and not re.search(r"\.rdata\$_ZL\d+" + re.escape(name) + r"\b", kept):
            entries.append((f"shader.{path}.not_in_ship_exe", 1))
            continue
        raw = shader["raw_bytes"]
        embedded = shader["embedded"].encode("utf-8")
        total_raw += raw
        total_embedded += shader["embedded_bytes"]
        all_text += embedded
        entries.append((f"shader.{path}.raw", raw))
        entries.append((f"shader.{path}.embedded", shader["embedded_bytes"]))
        entries.append((f"shader.{path}.compressed", lzma_raw(embedded) if embedded else 0))
        packed = packed_size(pack, embedded) if embedded else 0
        if packed is not None:
            entries.append((f"shader.{path}.packed", packed))
    entries.append(("shaders.raw", total_raw))
    entries.append(("shaders.embedded", total_embedded))
    entries.append(("shaders.compressed_together", lzma_raw(all_text) if all_text else 0))
    packed = packed_size(pack, all_text) if all_text else None
    if packed is not None:
        entries.append(("shaders.packed_together", packed))
    return entries


# The music's parts (issue 12: synth + player + song <= 8,000 packed bytes), from the packer
# sidecar's symbols: each symbol's packed bytes, by the object file it came from.
AUDIO_PARTS = {  # object file -> part
    "dsp.cpp.obj": "synth", "render.cpp.obj": "synth",
    "song.cpp.obj": "player", "soundtrack.cpp.obj": "player", "sound.cpp.obj": "player",
}
AUDIO_BUDGET = 8000


def audio_entries(build):
    """Ledger lines for the synth, the player and the song, packed and unpacked, and their sum."""
    figures = pack_figures(build)
    if not figures:
        return []
    packed = {"synth": 0.0, "player": 0.0, "song": 0.0}
    raw = {"synth": 0, "player": 0, "song": 0}
    for symbol in figures.get("symbols", []):
        name = symbol["name"]
        obj = re.search(r"([\w.-]+\.obj)\)?$", name)
        part = AUDIO_PARTS.get(obj.group(1)) if obj else None
        if re.search(r"\bSONG_DATA\b", name):
            part = "song"  # the stream itself, out of soundtrack.cpp's symbols
        if part:
            packed[part] += symbol["packed"]
            raw[part] += symbol["size"]
    entries = []
    for part in ("synth", "player", "song"):
        entries.append((f"audio.{part}.packed", round(packed[part])))
        entries.append((f"audio.{part}.unpacked", raw[part]))
    entries.append(("audio.total.packed", round(sum(packed.values()))))
    stream = os.path.join(build, "gen-song", "song.bin")
    if os.path.exists(stream):
        entries.append(("audio.song.stream_bytes", os.path.getsize(stream)))
    return entries


def read_ledger(path):
    values = {}
    if os.path.exists(path):
        for line in open(path):
            if line.strip() and not line.startswith("#"):
                key, value = line.split()[:2]
                values[key] = int(value)
    return values


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    entries = measure(build) + audio_entries(build)
    committed = read_ledger(LEDGER)
    lines = []
    for key, value in entries:
        old = committed.get(key)
        delta = "" if old is None else f"{value - old:+d}" if value != old else "="
        lines.append(f"{key:<44} {value:>8} {delta:>8}")
    report = os.path.join(build, "intro.exe.report.txt")
    head = ["size ledger (bytes; delta against tests/size-ledger.txt)"]
    values = dict(entries)
    head.append(f"intro.exe {values['exe.packed_bytes']} bytes of 65536 "
                f"({65536 - values['exe.packed_bytes']} left); unpacked {values['exe.unpacked_bytes']}, "
                f"xz raw LZMA of the unpacked exe {values['exe.unpacked_lzma_bytes']}")
    figures = pack_figures(build)
    if figures:
        # the packer's two figures of merit, on one line every build
        lzma = figures["best_raw_lzma_bytes"]
        ratio = f"{figures['stream_bytes'] / lzma:.3f} x the best raw LZMA ({lzma})" if lzma > 0 else "no LZMA figure"
        # against issue 17's targets (stream <= 0.75 x raw LZMA, fixed cost <= 2,000 B), so
        # that every build says where the packer stands
        met = lambda ok: "met" if ok else "NOT met"
        ratio_ok = lzma > 0 and figures["stream_bytes"] <= 0.75 * lzma
        fixed_ok = figures["fixed_bytes"] <= 2000
        head.append(f"packer: stream {figures['stream_bytes']} = {ratio}; fixed cost "
                    f"{figures['fixed_bytes']} + padding {figures['parts']['padding']}; "
                    f"targets: ratio <= 0.750 {met(ratio_ok)}, fixed <= 2000 {met(fixed_ok)}")
    if os.path.exists(report):
        head.append("packer report: " + report)
    text = "\n".join(head + lines) + "\n"
    with open(os.path.join(build, "size.txt"), "w") as f:
        f.write(text)
    print(text, end="")
    if "--update" in sys.argv:
        with open(LEDGER, "w") as f:
            f.write("# Size ledger, written by tools/lib/size_ledger.py --update; compare with build/size.txt\n")
            for key, value in entries:
                f.write(f"{key} {value}\n")
        print(f"updated {os.path.relpath(LEDGER, ROOT)}")


if __name__ == "__main__":
    main()
