#!/usr/bin/python3
"""Every shader in shaders/ compiles with glslangValidator (OpenGL GLSL 4.60), after our
`#include "x.glsl"` convention is resolved the way the build resolves it.
usage: compile_all.py SHADER_DIR"""
import glob
import os
import re
import subprocess
import sys
import tempfile

STAGES = (".vert", ".frag", ".comp", ".geom", ".tesc", ".tese")


def resolve(path, seen):
    out = []
    for line in open(path):
        m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
        if m:
            target = os.path.join(os.path.dirname(path), m.group(1))
            if target not in seen:
                seen.add(target)
                out.append(resolve(target, seen))
            out.append("\n")  # keep line numbers of the including file close
            continue
        out.append(line)
    return "".join(out)


failures = 0
files = sorted(f for f in glob.glob(os.path.join(sys.argv[1], "*")) if f.endswith(STAGES))
tmp = tempfile.mkdtemp(prefix="glsl-")
for path in files:
    resolved = os.path.join(tmp, os.path.basename(path))
    with open(resolved, "w") as f:
        f.write(resolve(path, set()))
    r = subprocess.run(["glslangValidator", resolved], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(f"{'ok  ' if r.returncode == 0 else 'FAIL'} {os.path.basename(path)}")
    if r.returncode:
        print(r.stdout)
        failures += 1
print(f"{len(files) - failures} passed, {failures} failed")
sys.exit(1 if failures or not files else 0)
