#!/usr/bin/python3
"""Every shader in shaders/ compiles and links with glslangValidator (OpenGL GLSL 4.60), program
by program, as the renderer links them: the vertex and fragment stage of a program together
(`glslangValidator -l`, which also checks that the vertex outputs match the fragment inputs),
each compute shader alone. Includes are resolved by glslmin's own resolver; a compiler message
names the file and line of shaders/ it is about (not of the resolved temporary file).
usage: compile_all.py SHADER_DIR"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
from shader_sources import GlslError, resolve_includes, source_line, stage_files  # noqa: E402

# The programs src/render/renderer.cpp and src/precompute/ibl.cpp link (gl_program /
# gl_compute_program). A stage file in no program fails the test: add its program here.
PROGRAMS = [
    ("scene", ["scene.vert", "scene.frag"]),
    ("post", ["post.vert", "post.frag"]),
    ("sky", ["post.vert", "sky.frag"]),
    ("irradiance", ["irradiance.comp"]),
    ("prefilter", ["prefilter.comp"]),
    ("brdf_lut", ["brdf_lut.comp"]),
    ("overlay_text", ["overlay.vert", "overlay_text.frag"]),
    ("overlay", ["overlay.vert", "overlay.frag"]),
    # the look (issue 13): src/render/{shadow,bloom,aa,value_check}_pass.cpp, precompute/occlusion.cpp
    ("shadow", ["scene.vert", "shadow.frag"]),
    ("voxel", ["scene.vert", "voxel.frag"]),
    ("bloom", ["post.vert", "bloom.frag"]),
    ("fxaa", ["post.vert", "fxaa.frag"]),
    ("value_check", ["value_check.comp"]),
]


def main():
    folder = sys.argv[1]
    files = {os.path.basename(f): f for f in stage_files(folder)}
    failures = passed = 0
    covered = set()
    tmp = tempfile.mkdtemp(prefix="glsl-")
    for name, stages in PROGRAMS:
        missing = [s for s in stages if s not in files]
        if missing:
            print(f"FAIL {name}: {', '.join(missing)} not in {folder}")
            failures += 1
            continue
        covered.update(stages)
        paths, origins, resolved = [], {}, {}
        try:
            for s in stages:
                text, orig = resolve_includes(files[s])
                path = os.path.join(tmp, name + "_" + s)
                with open(path, "w") as f:
                    f.write(text)
                paths.append(path)
                origins[path] = orig
                resolved[path] = files[s]
        except GlslError as e:
            print(f"FAIL {name}: {e}")
            failures += 1
            continue
        cmd = ["glslangValidator"] + (["-l"] if len(paths) > 1 else []) + paths
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        print(f"{'ok  ' if r.returncode == 0 else 'FAIL'} {name} ({' + '.join(stages)})")
        passed += r.returncode == 0
        if r.returncode:
            # one file per message block: glslang prints the file's path before its messages
            cur = None
            for line in r.stdout.splitlines():
                if line.strip() in origins:
                    cur = line.strip()
                    print(f"  {resolved[cur]}")
                    continue
                # a lone file's messages say "0:LINE", linked files' say "PATH:LINE"
                m = re.match(r"(ERROR|WARNING): (\S+?):(\d+): (.*)", line)
                at = m and (cur if m.group(2) == "0" else m.group(2))
                if at in origins:
                    where = source_line(origins[at], int(m.group(3))) or f"{resolved[at]}:?"
                    line = f"{m.group(1)}: {where}: {m.group(4)}"
                print("  " + line)
            failures += 1
    for s in sorted(set(files) - covered):
        print(f"FAIL {s}: in no program of compile_all.py's PROGRAMS (add the program it belongs to)")
        failures += 1
    print(f"{passed} passed, {failures} failed")
    return 1 if failures or not files else 0


if __name__ == "__main__":
    sys.exit(main())
