"""Command line: tools/glslmin [--keep NAME,...] [--format text|header]
[--readable] [-o OUT] FILE..."""
import argparse
import errno
import json
import os
import stat
import sys
import tempfile
import threading
import traceback

from . import GlslError
from .analyse import Analysis
from .header import identifiers, make_header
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


def minify_units(paths, keep=(), stats=None, rename_bound=False):
    """Minify several files together (consistent renaming). Returns texts."""
    tus = [load(p) for p in paths]
    for tu in tus:
        rewrite(tu, keep, stats)
    analyses = [Analysis(tu, keep, rename_bound) for tu in tus]
    rename(analyses, keep)
    return [print_tu(tu) for tu in tus]


def minify(path, keep=(), readable_only=False, rename_bound=False):
    if readable_only:
        load(path)            # validate: a file that does not parse is an error
        return readable(path)
    return minify_units([path], keep, rename_bound=rename_bound)[0]


def _umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_output(path, text):
    """Writes `text` (UTF-8) to `path` so that a failure leaves what was there:
    * a regular file or a new name: a temp file in the same folder, renamed over it; a new
      file gets the mode the umask gives (0666 & ~umask), a replaced one keeps its mode;
    * a symlink: the same, at the file it points to (the link stays a link);
    * an existing FIFO, character device or socket: written through (it cannot be replaced
      by a rename without destroying it, e.g. /dev/stdout);
    * anything else (a folder, a block device): refused.
    Raises OSError (with strerror) on failure."""
    data = text.encode('utf-8')
    try:
        st = os.stat(path)            # follows a symlink: what would be written
    except FileNotFoundError:
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):
        if stat.S_ISFIFO(st.st_mode) or stat.S_ISCHR(st.st_mode) or stat.S_ISSOCK(st.st_mode):
            with open(path, 'wb') as f:
                f.write(data)
            return
        raise OSError(errno.EISDIR if stat.S_ISDIR(st.st_mode) else errno.EINVAL,
                      'is a directory' if stat.S_ISDIR(st.st_mode) else
                      'not a regular file, FIFO or character device')
    target = os.path.realpath(path) if os.path.islink(path) else path
    mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
    d = os.path.dirname(os.path.abspath(target))
    fd, tmp = tempfile.mkstemp(dir=d, prefix='.glslmin-', suffix='.tmp')
    try:
        with os.fdopen(fd, 'wb') as f:
            f.write(data)
            f.flush()
            os.fchmod(f.fileno(), mode)
        os.replace(tmp, target)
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
    names = identifiers([path for path, _ in entries]) if fmt == 'header' else {}
    for path, text in entries:
        shaders.append({
            'file': path,
            'name': os.path.basename(path),
            'identifier': names.get(path),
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


# Deep nesting (a 20,000-term sum parses as a 20,000-deep tree) is handled by recursion; the
# work runs on a thread with a large stack so that this limit, not the C stack, is what stops it.
MAX_DEPTH = 150000
STACK_BYTES = 1 << 30


def main(argv=None):
    """Runs the tool; any unexpected exception becomes one line 'glslmin: internal error: ...'
    and exit 2, never a traceback (GLSLMIN_TRACEBACK=1 prints it, for debugging)."""
    result = []

    def work():
        try:
            result.append(_main(argv))
        except SystemExit as e:
            result.append(e.code if isinstance(e.code, int) else 2)
        except RecursionError:
            sys.stderr.write('glslmin: nesting too deep\n')
            result.append(1)
        except MemoryError:
            sys.stderr.write('glslmin: out of memory\n')
            result.append(1)
        except BaseException as e:  # noqa: B902 -- the guard of last resort
            if os.environ.get('GLSLMIN_TRACEBACK'):
                traceback.print_exc()
            msg = ' '.join(('%s: %s' % (type(e).__name__, e)).split())
            sys.stderr.write('glslmin: internal error: %s\n' % msg[:300])
            result.append(2)

    old_limit = sys.getrecursionlimit()
    old_stack = threading.stack_size()
    try:
        sys.setrecursionlimit(MAX_DEPTH)
        threading.stack_size(STACK_BYTES)
        t = threading.Thread(target=work, daemon=True)
        t.start()
        while t.is_alive():
            t.join(0.1)
    except KeyboardInterrupt:
        sys.stderr.write('glslmin: interrupted\n')
        return 130
    finally:
        threading.stack_size(old_stack)
        sys.setrecursionlimit(old_limit)
    return result[0] if result else 2


def _main(argv=None):
    ap = _Parser(prog='tools/glslmin', description='Minify GLSL shaders.')
    ap.add_argument('--keep', action='append', default=[], metavar='NAME,...',
                    help='names never renamed or removed')
    ap.add_argument('--format', choices=('text', 'header'), default='text')
    ap.add_argument('--readable', action='store_true',
                    help='only resolve includes and strip comments/blank space')
    ap.add_argument('--rename-bound', action='store_true',
                    help='also rename uniforms that have a binding (the host binds them by '
                         'binding point, never by name)')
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
            text = minify(args.files[0], keep, args.readable, args.rename_bound)
            entries = [(args.files[0], text)]
        else:
            stages = [f for f in args.files if f.endswith(STAGES)]
            if args.readable:
                texts = [minify(f, keep, True) for f in stages]
            else:
                texts = minify_units(stages, keep, rename_bound=args.rename_bound)
            entries = list(zip(stages, texts))
            text = make_header(entries, args.files)
        sizes = sizes_json(entries, args.format, args.readable) if args.sizes else None
    except GlslError as e:
        sys.stderr.write('%s\n' % e)
        return 1
    except RecursionError:
        sys.stderr.write('%s:1:1: nesting too deep (expressions or statements nested '
                         'tens of thousands deep)\n' % args.files[0])
        return 1
    outputs = [(args.out, text)] if args.out else []
    if sizes is not None:
        outputs.append((args.sizes, sizes))
    for path, data in outputs:
        try:
            write_output(path, data)
        except OSError as e:
            sys.stderr.write('glslmin: cannot write %s: %s\n' % (path, e.strerror or e))
            return 1
    if not args.out:
        try:
            sys.stdout.buffer.write(text.encode('utf-8'))
            sys.stdout.flush()
        except BrokenPipeError:
            # the reader went away (| head): not our error; keep Python from reporting it
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 1
        except OSError as e:
            sys.stderr.write('glslmin: cannot write to standard output: %s\n' % (e.strerror or e))
            return 1
    return 0
