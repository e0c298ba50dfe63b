"""Command line: tools/glslmin [--keep NAME,...] [--format text|header]
[--readable] [-o OUT] FILE..."""
import argparse
import json
import os
import sys
import tempfile

from . import GlslError
from .analyse import Analysis
from .header import c_identifier, make_header
from .parser import parse
from .preprocess import directive_text, preprocess, resolve_includes
from .printer import join, print_tu
from .rename import rename
from .rewrite import rewrite

STAGES = ('.vert', '.frag', '.comp', '.geom', '.tesc', '.tese')


def readable(path):
    """Includes resolved, comments and blank space removed, lines kept."""
    out = []
    for line in preprocess(path, expand=False):
        if line[0].text == '#':
            out.append(directive_text(line) + '\n')
        else:
            out.append(join([t.text for t in line]))
    return ''.join(out)


def load(path):
    return parse(preprocess(path, expand=True))


def minify_units(paths, keep=(), stats=None):
    """Minify several files together (consistent renaming). Returns texts."""
    tus = [load(p) for p in paths]
    for tu in tus:
        rewrite(tu, keep, stats)
    analyses = [Analysis(tu, keep) for tu in tus]
    rename(analyses, keep)
    return [print_tu(tu) for tu in tus]


def minify(path, keep=(), readable_only=False):
    if readable_only:
        load(path)            # validate: a file that does not parse is an error
        return readable(path)
    return minify_units([path], keep)[0]


def write_atomic(path, text):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix='.glslmin-', suffix='.tmp')
    try:
        with os.fdopen(fd, 'w', encoding='utf-8', newline='\n') as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def sizes_json(entries, fmt, readable_only):
    """The --sizes sidecar: per shader file the bytes of its source with includes resolved
    (`raw_bytes`), of the text embedded (`embedded_bytes`, UTF-8, no terminating NUL), the text
    itself (`embedded`, for tools that compress it) and, in header mode, the C identifier it got.
    Tools read this instead of scraping the header or re-deriving the identifier rule."""
    shaders = []
    for path, text in entries:
        shaders.append({
            'file': path,
            'name': os.path.basename(path),
            'identifier': c_identifier(path) if fmt == 'header' else None,
            'raw_bytes': len(resolve_includes(path)[0].encode('utf-8')),
            'embedded_bytes': len(text.encode('utf-8')),
            'embedded': text,
        })
    doc = {'generator': 'tools/glslmin', 'format': fmt, 'minified': not readable_only,
           'shaders': shaders}
    return json.dumps(doc, indent=1, ensure_ascii=False) + '\n'


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        sys.stderr.write('glslmin: error: %s\n' % message)
        sys.exit(2)


def main(argv=None):
    ap = _Parser(prog='tools/glslmin', description='Minify GLSL shaders.')
    ap.add_argument('--keep', action='append', default=[], metavar='NAME,...',
                    help='names never renamed or removed')
    ap.add_argument('--format', choices=('text', 'header'), default='text')
    ap.add_argument('--readable', action='store_true',
                    help='only resolve includes and strip comments/blank space')
    ap.add_argument('-o', dest='out', metavar='OUT')
    ap.add_argument('--sizes', metavar='FILE.json',
                    help='also write per-shader sizes, identifiers and texts as JSON')
    ap.add_argument('files', nargs='+', metavar='FILE')
    args = ap.parse_args(argv)
    keep = set()
    for k in args.keep:
        keep.update(n.strip() for n in k.split(',') if n.strip())
    if args.format == 'text' and len(args.files) != 1:
        ap.error('--format text takes exactly one FILE')
    if args.format == 'header':
        if not args.out:
            ap.error('--format header needs -o OUT')
        for f in args.files:
            if not f.endswith(STAGES + ('.glsl',)):
                ap.error("'%s': not a stage file (%s) nor a .glsl snippet"
                         % (f, ' '.join(STAGES)))
    try:
        if args.format == 'text':
            text = minify(args.files[0], keep, args.readable)
            entries = [(args.files[0], text)]
        else:
            stages = [f for f in args.files if f.endswith(STAGES)]
            if args.readable:
                texts = [minify(f, keep, True) for f in stages]
            else:
                texts = minify_units(stages, keep)
            entries = list(zip(stages, texts))
            text = make_header(entries, args.files)
        sizes = sizes_json(entries, args.format, args.readable) if args.sizes else None
    except GlslError as e:
        sys.stderr.write('%s\n' % e)
        return 1
    except RecursionError:
        sys.stderr.write('%s:1:1: nesting too deep\n' % args.files[0])
        return 1
    outputs = [(args.out, text)] if args.out else []
    if sizes is not None:
        outputs.append((args.sizes, sizes))
    for path, data in outputs:
        try:
            write_atomic(path, data)
        except OSError as e:
            sys.stderr.write('glslmin: cannot write %s: %s\n' % (path, e.strerror))
            return 1
    if not args.out:
        sys.stdout.write(text)
    return 0
