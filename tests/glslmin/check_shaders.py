#!/usr/bin/env python3
"""Minify every project shader (shaders/*.vert|frag|comp|geom|tesc|tese), in
text form one by one and as one header call, and compile each output with
glslangValidator.  Usage: check_shaders.py [SHADER_DIR] [GLSLANG]."""
import glob
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, 'tools', 'glslmin')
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
