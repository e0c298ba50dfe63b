#!/usr/bin/python3
"""Every shader in shaders/ compiles with glslangValidator (OpenGL GLSL 4.60), after our
`#include "x.glsl"` convention is resolved the way the build resolves it.
usage: compile_all.py SHADER_DIR"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
from shader_sources import resolve_includes, stage_files  # noqa: E402

failures = 0
files = stage_files(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="glsl-")
for path in files:
    resolved = os.path.join(tmp, os.path.basename(path))
    with open(resolved, "w") as f:
        f.write(resolve_includes(path, keep_lines=True))
    r = subprocess.run(["glslangValidator", resolved], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(f"{'ok  ' if r.returncode == 0 else 'FAIL'} {os.path.basename(path)}")
    if r.returncode:
        print(r.stdout)
        failures += 1
print(f"{len(files) - failures} passed, {failures} failed")
sys.exit(1 if failures or not files else 0)
