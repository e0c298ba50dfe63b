#!/usr/bin/env python3
"""glslmin against another GLSL minifier on the corpus, after compression per file.

    compare_minifier.py --glslx PATH/TO/glslx [--files NAME...] [--show]

The best public GLSL minifier we could install from the package registries is GLSLX (npm
package `glslx`: renaming, constant inlining, dead code, `if (false)` removal). It reads only
GLSL ES 1.00 (WebGL 1), so both tools get the same ES 1.00 text, derived mechanically from
each corpus fragment shader (`#version` dropped, `precision highp float;` added, layout
qualifiers dropped, `in` -> `varying`, the output variable -> gl_FragColor, texture() ->
texture2D()). GLSLX runs with --renaming=internal-only (uniform names kept, as glslmin keeps
the names of uniforms without a location); it still renames varyings, which glslmin does not
without a location: a few bytes in its favour. Shaders GLSLX cannot read (compute, switch,
textureLod, integer operators...) are listed and left out. Both outputs must compile with
glslangValidator as ES 1.00.

Size = raw LZMA1 (xz -9e, no container) of each output file, summed; the ratio is
glslmin / other, and per file. The other tool is not part of the project: install it
yourself (`npm install glslx` in a scratch folder) and pass its path."""
import argparse
import lzma
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import support  # noqa: E402
from glslmin_lib.cli import minify  # noqa: E402


def lzma_raw(data):
    return len(lzma.compress(data, format=lzma.FORMAT_RAW, filters=[
        {"id": lzma.FILTER_LZMA1, "preset": 9 | lzma.PRESET_EXTREME}]))


def to_es100(text):
    """The ES 1.00 form of a GLSL 4.60 fragment shader written in the common subset, or
    None if the shader uses something this mechanical translation does not cover."""
    code = re.sub(r'//[^\n]*|/\*.*?\*/', '', text, flags=re.S)
    if re.search(r'\b(switch|textureLod|texelFetch|uint|uvec\d|flat|imageStore|shared)\b',
                 code):
        return None
    text = re.sub(r'^\s*#version.*\n', '', text, count=1)
    text = re.sub(r'\blayout\s*\([^)]*\)\s*', '', text)
    m = re.search(r'^\s*out\s+vec4\s+(\w+)\s*;\s*$', text, re.M)
    if not m:
        return None
    text = text[:m.start()] + text[m.end():]
    text = re.sub(r'\b%s\b' % m.group(1), 'gl_FragColor', text)
    text = re.sub(r'^(\s*)in\s+', r'\1varying ', text, flags=re.M)
    text = re.sub(r'\btexture\s*\(', 'texture2D(', text)
    return 'precision highp float;\n' + text


def compiles_es(text):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, 'x.frag')
        with open(p, 'w') as f:
            f.write('#version 100\n' + text)
        r = subprocess.run([support.GLSLANG, p], capture_output=True, text=True)
        return r.returncode == 0, r.stdout


def run_glslx(glslx, text):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, 'shader.glsl')
        with open(p, 'w') as f:
            f.write(re.sub(r'\bvoid\s+main\b', 'export void main', text))
        out = os.path.join(d, 'out.txt')
        node = shutil.which('node') or 'node'
        r = subprocess.run([node, glslx, p, '--format=json', '--renaming=internal-only',
                            '--output=' + out], capture_output=True, text=True)
        if r.returncode or not os.path.exists(out):
            return None, (r.stdout + r.stderr).strip().split('\n')[0]
        import json
        with open(out) as f:
            shaders = json.load(f)['shaders']
        return shaders[0]['contents'] + '\n', None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--glslx', required=True, help='path of the glslx script (node)')
    ap.add_argument('--files', nargs='*', help='corpus files (default: all fragment shaders)')
    ap.add_argument('--show', action='store_true', help='print both outputs')
    args = ap.parse_args()
    names = args.files or [n for n in support.corpus_shaders() if n.endswith('.frag')]
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name in names:
            with open(support.corpus_file(name)) as f:
                es = to_es100(f.read())
            if es is None:
                print('%-24s left out: not in the ES 1.00 subset the translation covers' % name)
                continue
            other, err = run_glslx(args.glslx, es)
            if other is None:
                print('%-24s left out: glslx: %s' % (name, err))
                continue
            path = os.path.join(d, name)
            with open(path, 'w') as f:
                f.write(es)
            ours = minify(path)
            for who, text in (('glslmin', ours), ('glslx', other)):
                ok, log = compiles_es(text)
                if not ok:
                    sys.exit('%s: %s output does not compile as ES 1.00:\n%s\n%s'
                             % (name, who, log, text))
            if args.show:
                print('--- %s\nglslmin: %sglslx:   %s' % (name, ours, other))
            rows.append((name, len(es.encode()), len(ours), len(other),
                         lzma_raw(ours.encode()), lzma_raw(other.encode())))
    if not rows:
        sys.exit('nothing compared')
    print('%-24s %7s %8s %8s %9s %9s %6s' % ('shader', 'input', 'glslmin', 'glslx', 'glslmin.xz',
                                              'glslx.xz', 'ratio'))
    for name, raw, a, b, ca, cb in rows:
        print('%-24s %7d %8d %8d %9d %9d %6.3f' % (name, raw, a, b, ca, cb, ca / cb))
    tot = [sum(r[k] for r in rows) for k in range(1, 6)]
    print('%-24s %7d %8d %8d %9d %9d %6.3f' % ('total (%d files)' % len(rows), *tot,
                                              tot[3] / tot[4]))
    print('ratio after xz per file: %.3f (raw %.3f)' % (tot[3] / tot[4], tot[1] / tot[2]))


if __name__ == '__main__':
    main()
