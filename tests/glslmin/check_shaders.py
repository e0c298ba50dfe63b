#!/usr/bin/env python3
"""Minify every project shader (shaders/*.vert|frag|comp|geom|tesc|tese), in
text form one by one and as one header call, and compile each output with
glslangValidator; the minified output must compute what the source computes (the
same SPIR-V after spirv-opt -O, up to ids and names: support.optimized_spirv).
Usage: check_shaders.py [SHADER_DIR] [GLSLANG]."""
import glob
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, 'tools', 'glslmin')
sys.path.insert(0, HERE)
import support  # noqa: E402
from glslmin_lib.cli import readable  # noqa: E402
STAGES = ('vert', 'frag', 'comp', 'geom', 'tesc', 'tese')


def main():
    sdir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, 'shaders')
    glslang = sys.argv[2] if len(sys.argv) > 2 else 'glslangValidator'
    files = sorted(f for s in STAGES for f in glob.glob(os.path.join(sdir, '*.' + s)))
    if not files:
        print('no shaders in %s yet: nothing to check' % sdir)
        return 0
    failed = 0
    raw = small = 0
    with tempfile.TemporaryDirectory() as d:
        for f in files:
            stage = f.rsplit('.', 1)[1]
            for mode in ([], ['--readable']):
                out = os.path.join(d, 'out.' + stage)
                p = subprocess.run([sys.executable, TOOL, '-o', out] + mode + [f],
                                   capture_output=True, text=True)
                if p.returncode != 0:
                    print('FAIL minify %s %s\n%s' % (' '.join(mode), f, p.stderr))
                    failed += 1
                    continue
                c = subprocess.run([glslang, '-S', stage, out], capture_output=True, text=True)
                if c.returncode != 0:
                    print('FAIL compile %s %s\n%s%s' % (' '.join(mode), f, c.stdout, c.stderr))
                    failed += 1
                if not mode:
                    raw += os.path.getsize(f)
                    small += os.path.getsize(out)
                    with open(out) as fh:
                        text = fh.read()
                    ok_a, log_a, a = support.optimized_spirv(readable(f), stage)
                    ok_b, log_b, b = support.optimized_spirv(text, stage)
                    pa, pb = support.spirv_dis_profile(a), support.spirv_dis_profile(b)
                    if not (ok_a and ok_b) or pa != pb:
                        diff = sorted(k for k in set(pa) | set(pb) if pa[k] != pb[k])[:5]
                        print('FAIL %s: optimized SPIR-V differs: %s%s%s'
                              % (f, diff, log_a, log_b))
                        failed += 1
        h = os.path.join(d, 'shaders.h')
        p = subprocess.run([sys.executable, TOOL, '--format', 'header', '-o', h] + files,
                           capture_output=True, text=True)
        if p.returncode != 0:
            print('FAIL header\n' + p.stderr)
            failed += 1
    print('%d shaders, %d -> %d bytes, %d failures' % (len(files), raw, small, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
