"""Preprocessing: include resolution and preprocessor-line handling.

Two modes:
* expand (minified output): #include is resolved (each file once per shader,
  nested allowed, path relative to the including file), #define/#undef are
  recorded and every macro defined in the files is expanded (object-like and
  function-like, with ## pasting), #if/#ifdef/#ifndef/#elif/#else/#endif are
  evaluated and only the live branch is kept.  #version, #extension and
  #pragma are kept as 'dir' tokens; #line is dropped; #error is an error.
  As the GLSL spec says, an undefined identifier in #if is an error, and so
  is testing a GL_* macro that only the driver could define (the result
  would depend on the driver).
* raw (readable output): #include is resolved, every other line (directives
  included) is kept as it is, as lists of tokens per logical line.
"""
import os
import stat

from . import GlslError, error_at
from .lexer import Token, lex

# Predefined by every desktop GL implementation (the others are unknown here).
KNOWN_GL_MACROS = {'GL_core_profile', 'GL_compatibility_profile', 'GL_ES',
                   'GL_SPIRV', 'VULKAN', '__VERSION__', '__LINE__', '__FILE__'}


class Macro:
    def __init__(self, name, params, body):
        self.name = name
        self.params = params      # None for object-like
        self.body = body          # list of tokens


def _lines(toks):
    """Split a token list into logical lines (lists of tokens without 'nl')."""
    cur = []
    for t in toks:
        if t.kind == 'nl' or t.kind == 'eof':
            yield cur
            cur = []
        else:
            cur.append(t)


# Bounds that keep a hostile or mistaken input from taking unbounded memory or time: no real
# shader comes near them (the project's largest, scene.frag with its include, is 6 kB and
# expands to about 2,000 tokens).
MAX_FILE_BYTES = 4 << 20
MAX_EXPANDED_TOKENS = 250_000


def _located_decode(data, path):
    """Text of UTF-8 `data`; a bad byte is an error at its line and column (a UTF-8 BOM at the
    start is dropped: editors on Windows write one)."""
    if data.startswith(b'\xef\xbb\xbf'):
        data = data[3:]
    try:
        return data.decode('utf-8')
    except UnicodeDecodeError as e:
        before = data[:e.start]
        line = before.count(b'\n') + 1
        col = len(before) - (before.rfind(b'\n') + 1) + 1
        raise GlslError(path, line, col, 'not UTF-8 text (byte 0x%02x)' % data[e.start])


def _read(path, tok):
    """Text of a source file. An #include must name a regular file (not a FIFO or device,
    which could block or never end); any file is read up to MAX_FILE_BYTES."""
    def fail(message):
        if tok is None:
            return GlslError(path, 1, 1, message)
        return error_at(tok, "cannot include '%s': %s" % (path, message))
    try:
        if tok is not None and not stat.S_ISREG(os.stat(path).st_mode):
            raise fail('not a regular file')
        with open(path, 'rb') as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise fail('cannot read file: %s' % e.strerror if tok is None else e.strerror)
    if len(data) > MAX_FILE_BYTES:
        raise fail('file larger than %d MiB' % (MAX_FILE_BYTES >> 20))
    return _located_decode(data, path)


def _include_path(line, cur_file):
    if len(line) != 3 or line[2].kind != 'str':
        raise error_at(line[1], 'expected #include "file"')
    name = line[2].text[1:-1]
    return os.path.normpath(os.path.join(os.path.dirname(cur_file), name))


def directive_text(line):
    """Minimal text of a directive line: '#name rest' with single spaces."""
    parts = ['#' + (line[1].text if len(line) > 1 else '')]
    prev = None
    rest = []
    from .printer import need_space
    for k, t in enumerate(line[2:]):
        # "#define F (x)" is not "#define F(x)": keep that one space
        keep = k == 1 and line[1].text == 'define' and t.space
        # drivers parse "#extension name : behavior" ad hoc: keep its spaces
        keep = keep or (line[1].text == 'extension' and t.space)
        if prev is not None and (keep or need_space(prev.text, t.text)):
            rest.append(' ')
        rest.append(t.text)
        prev = t
    if rest:
        parts.append(' ' + ''.join(rest))
    return ''.join(parts)


class Preprocessor:
    def __init__(self, path, expand=True):
        self.path = path
        self.expand_mode = expand
        self.included = set()
        self.macros = {}
        self.version = 110
        self.profile = 'core'
        self.out = []          # expand mode: tokens; raw mode: lines
        self.conds = []        # [active, taken, seen_else, tok]
        self.pending = []      # non-directive tokens waiting for expansion
        self.expanded = 0      # tokens produced by macro substitution so far (bounded)

    # -- driver --------------------------------------------------------------
    def run(self):
        self.process_file(self.path, None)
        if self.conds:
            raise error_at(self.conds[-1][3], 'unterminated conditional directive')
        self.flush()
        return self.out

    def active(self):
        return all(c[0] for c in self.conds)

    def process_file(self, path, tok):
        key = os.path.realpath(path)
        if key in self.included:
            return
        self.included.add(key)
        toks = lex(_read(path, tok), path)
        depth = len(self.conds)
        for line in _lines(toks):
            if not line:
                continue
            if line[0].text == '#':
                self.directive(line, path)
            elif not self.expand_mode:
                self.out.append(line)
            elif self.active():
                self.pending.extend(line)
        if len(self.conds) != depth:
            raise error_at(self.conds[-1][3], 'unterminated conditional directive')

    def flush(self):
        if self.pending:
            self.out.extend(self.expand(self.pending))
            self.pending = []

    # -- directives ----------------------------------------------------------
    def directive(self, line, path):
        name = line[1].text if len(line) > 1 else ''
        if not self.expand_mode:
            if name == 'include':
                self.process_file(_include_path(line, path), line[0])
            else:
                self.out.append(line)
            return
        if name in ('if', 'ifdef', 'ifndef', 'elif', 'else', 'endif'):
            self.flush()
            self.conditional(name, line)
            return
        if not self.active():
            return
        self.flush()
        if name == 'include':
            self.process_file(_include_path(line, path), line[0])
        elif name == 'define':
            self.define(line)
        elif name == 'undef':
            if len(line) != 3 or line[2].kind != 'id':
                raise error_at(line[0], 'expected #undef NAME')
            self.macros.pop(line[2].text, None)
        elif name == 'version':
            if len(line) < 3 or line[2].kind != 'num':
                raise error_at(line[0], 'expected #version NUMBER')
            self.version = int(line[2].text)
            if len(line) > 3:
                self.profile = line[3].text
            self.out.append(Token('dir', directive_text(line), line[0].file,
                                  line[0].line, line[0].col))
        elif name == 'pragma' and len(line) == 3 and line[2].text == 'once':
            pass      # C's include guard, for files shared with C++: includes are once anyway
        elif name in ('extension', 'pragma'):
            self.out.append(Token('dir', directive_text(line), line[0].file,
                                  line[0].line, line[0].col))
        elif name == 'line' or name == '':
            pass
        elif name == 'error':
            raise error_at(line[0], '#error ' + directive_text(line)[7:])
        else:
            raise error_at(line[0], "unknown preprocessor directive '#%s'" % name)

    def define(self, line):
        if len(line) < 3 or line[2].kind != 'id':
            raise error_at(line[0], 'expected #define NAME')
        name = line[2].text
        if name.startswith('GL_') or name.startswith('__'):
            raise error_at(line[2], "macro name '%s' is reserved" % name)
        rest = line[3:]
        params = None
        if rest and rest[0].text == '(' and not rest[0].space:
            params = []
            i = 1
            while True:
                if i >= len(rest):
                    raise error_at(line[2], 'unterminated macro parameter list')
                t = rest[i]
                if t.text == ')' and not params:
                    i += 1
                    break
                if t.kind != 'id':
                    raise error_at(t, 'expected macro parameter name')
                params.append(t.text)
                i += 1
                if i < len(rest) and rest[i].text == ',':
                    i += 1
                    continue
                if i < len(rest) and rest[i].text == ')':
                    i += 1
                    break
                raise error_at(rest[min(i, len(rest) - 1)], "expected ',' or ')'")
            rest = rest[i:]
        self.macros[name] = Macro(name, params, rest)

    def conditional(self, name, line):
        if name in ('if', 'ifdef', 'ifndef'):
            parent = self.active()
            if not parent:
                val = False
            elif name == 'if':
                val = self.eval_if(line)
            else:
                if len(line) != 3 or line[2].kind != 'id':
                    raise error_at(line[0], 'expected #%s NAME' % name)
                val = self.is_defined(line[2])
                if name == 'ifndef':
                    val = not val
            self.conds.append([val, val, False, line[0]])
            return
        if not self.conds:
            raise error_at(line[0], '#%s without #if' % name)
        c = self.conds.pop()
        parent = self.active()
        if name == 'endif':
            return
        if c[2]:
            raise error_at(line[0], '#%s after #else' % name)
        if name == 'else':
            val = parent and not c[1]
            self.conds.append([val, c[1] or val, True, c[3]])
        else:  # elif
            val = parent and not c[1] and self.eval_if(line)
            self.conds.append([val, c[1] or val, False, c[3]])

    def is_defined(self, tok):
        n = tok.text
        if n in self.macros:
            return True
        if n in ('GL_core_profile',):
            return self.profile != 'compatibility' and self.profile != 'es'
        if n == 'GL_compatibility_profile':
            return self.profile == 'compatibility'
        if n in ('__VERSION__', '__LINE__', '__FILE__'):
            return True
        if n in ('GL_ES', 'GL_SPIRV', 'VULKAN'):
            return False
        if n.startswith('GL_'):
            raise error_at(tok, "'%s' can only be defined by the driver; "
                                "conditionals on it are not supported" % n)
        return False

    # -- #if expressions ------------------------------------------------------
    def eval_if(self, line):
        toks = line[2:]
        if not toks:
            raise error_at(line[0], '#if without expression')
        # resolve defined first
        res = []
        i = 0
        while i < len(toks):
            t = toks[i]
            if t.text == 'defined':
                if i + 1 < len(toks) and toks[i + 1].text == '(':
                    if i + 3 >= len(toks) or toks[i + 3].text != ')':
                        raise error_at(t, 'bad defined()')
                    nt = toks[i + 2]
                    i += 4
                elif i + 1 < len(toks):
                    nt = toks[i + 1]
                    i += 2
                else:
                    raise error_at(t, 'bad defined')
                res.append(t.copy(kind='num', text='1' if self.is_defined(nt) else '0'))
                continue
            res.append(t)
            i += 1
        res = self.expand(res)
        for t in res:
            if t.kind == 'id':
                raise error_at(t, "undefined identifier '%s' in #if" % t.text)
        ev = _CondEval(res, line[0])
        v = ev.expr(0)
        if ev.i != len(res):
            raise error_at(res[ev.i], 'unexpected token in #if')
        return v != 0

    # -- macro expansion -------------------------------------------------------
    def predefined(self, t):
        if t.text == '__VERSION__':
            return t.copy(kind='num', text=str(self.version))
        if t.text == '__LINE__':
            return t.copy(kind='num', text=str(t.line))
        if t.text == '__FILE__':
            return t.copy(kind='num', text='0')
        if t.text == 'GL_core_profile' and self.is_defined(t):
            return t.copy(kind='num', text='1')
        if t.text == 'GL_compatibility_profile' and self.is_defined(t):
            return t.copy(kind='num', text='1')
        return None

    def expand(self, toks):
        """Macro expansion with rescanning: a replacement goes back in front of the rest of the
        input, so it is rescanned together with what follows (a function-like macro name at
        its end takes its arguments from there). Linear in the tokens produced."""
        out = []
        stack = list(reversed(toks))      # the rest of the input, next token last
        while stack:
            t = stack.pop()
            if t.kind != 'id':
                out.append(t)
                continue
            p = self.predefined(t)
            if p is not None:
                out.append(p)
                continue
            m = self.macros.get(t.text)
            if m is None or t.text in t.hide:
                out.append(t)
                continue
            hide = t.hide | {m.name}
            if m.params is None:
                stack.extend(reversed(self.substitute(m, {}, hide, t)))
                continue
            if not stack or stack[-1].text != '(':
                out.append(t)
                continue
            args = self.collect_args(stack, t)
            if len(args) == 1 and not args[0] and not m.params:
                args = []
            if len(args) != len(m.params):
                raise error_at(t, "macro '%s' expects %d arguments, got %d"
                               % (m.name, len(m.params), len(args)))
            stack.extend(reversed(self.substitute(m, dict(zip(m.params, args)), hide, t)))
        return out

    def collect_args(self, stack, name_tok):
        """Pops '(' arguments ')' off the input stack; returns the argument token lists."""
        stack.pop()                      # '('
        depth = 0
        args = [[]]
        while stack:
            t = stack.pop()
            if t.text == '(':
                depth += 1
            elif t.text == ')':
                if depth == 0:
                    return args
                depth -= 1
            elif t.text == ',' and depth == 0:
                args.append([])
                continue
            args[-1].append(t)
        raise error_at(name_tok, "unterminated call of macro '%s' "
                                 "(arguments must not cross a directive)" % name_tok.text)

    def count(self, n, at):
        """Bounds the work of macro expansion (a macro that doubles its body at each level
        would otherwise take memory without bound)."""
        self.expanded += n
        if self.expanded > MAX_EXPANDED_TOKENS:
            raise error_at(at, 'macro expansion produces more than %d tokens'
                           % MAX_EXPANDED_TOKENS)

    def substitute(self, m, args, hide, at):
        body = m.body
        out = []
        expanded = {}                    # each argument is expanded once, however often used
        for k, bt in enumerate(body):
            if bt.kind == 'id' and bt.text in args:
                pasted = (k > 0 and body[k - 1].text == '##') or \
                         (k + 1 < len(body) and body[k + 1].text == '##')
                arg = args[bt.text]
                if not pasted:
                    if bt.text not in expanded:
                        expanded[bt.text] = self.expand(arg)
                    arg = expanded[bt.text]
                self.count(len(arg), at)
                out.extend(a.copy(hide=a.hide | hide) for a in arg)
            else:
                self.count(1, at)
                out.append(bt.copy(file=at.file, line=at.line, col=at.col,
                                   hide=bt.hide | hide))
        # token pasting
        k = 0
        while k < len(out):
            if out[k].text == '##' and out[k].kind == 'op':
                if k == 0 or k + 1 >= len(out):
                    raise error_at(at, "'##' at the edge of macro '%s'" % m.name)
                text = out[k - 1].text + out[k + 1].text
                new = lex(text, at.file, keep_newlines=False)[:-1]
                if len(new) != 1:
                    raise error_at(at, "pasting gives '%s', not one token" % text)
                nt = out[k - 1].copy(kind=new[0].kind, text=text)
                out[k - 1:k + 2] = [nt]
                continue
            k += 1
        if out:
            out[0] = out[0].copy(space=at.space)
        return out


def _wrap(v):
    """#if arithmetic in 64-bit two's complement (as a C preprocessor's intmax_t), so that no
    expression grows without bound."""
    v &= (1 << 64) - 1
    return v - (1 << 64) if v >> 63 else v


def _div(a, b):
    """C division: the quotient truncated toward zero, in exact integer arithmetic."""
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


class _CondEval:
    """Integer expression evaluator for #if (C precedence)."""
    BIN = [('||',), ('&&',), ('|',), ('^',), ('&',), ('==', '!='),
           ('<', '>', '<=', '>='), ('<<', '>>'), ('+', '-'), ('*', '/', '%')]

    def __init__(self, toks, at):
        self.t = toks
        self.i = 0
        self.at = at

    def peek(self):
        return self.t[self.i].text if self.i < len(self.t) else None

    def expr(self, level):
        if level == len(self.BIN):
            return self.unary()
        v = self.expr(level + 1)
        while self.peek() in self.BIN[level]:
            op = self.peek()
            self.i += 1
            at = self.t[self.i - 1]
            r = self.expr(level + 1)
            if op in ('/', '%') and r == 0:
                raise error_at(at, 'division by zero in #if')
            if op in ('<<', '>>') and not 0 <= r < 64:
                raise error_at(at, 'shift count %d out of range 0..63 in #if' % r)
            v = _wrap({
                '||': lambda a, b: int(bool(a) or bool(b)),
                '&&': lambda a, b: int(bool(a) and bool(b)),
                '|': lambda a, b: a | b, '^': lambda a, b: a ^ b,
                '&': lambda a, b: a & b, '==': lambda a, b: int(a == b),
                '!=': lambda a, b: int(a != b), '<': lambda a, b: int(a < b),
                '>': lambda a, b: int(a > b), '<=': lambda a, b: int(a <= b),
                '>=': lambda a, b: int(a >= b), '<<': lambda a, b: a << b,
                '>>': lambda a, b: a >> b, '+': lambda a, b: a + b,
                '-': lambda a, b: a - b, '*': lambda a, b: a * b,
                '/': _div, '%': lambda a, b: a - b * _div(a, b),
            }[op](v, r))
        return v

    def unary(self):
        p = self.peek()
        if p in ('+', '-', '!', '~'):
            self.i += 1
            v = self.unary()
            return _wrap({'+': v, '-': -v, '!': int(not v), '~': ~v}[p])
        if p == '(':
            self.i += 1
            v = self.expr(0)
            if self.peek() != ')':
                raise error_at(self.at, "expected ')' in #if")
            self.i += 1
            return v
        if self.i < len(self.t) and self.t[self.i].kind == 'num':
            tok = self.t[self.i]
            self.i += 1
            s = tok.text.rstrip('uU')
            try:
                if s[:2].lower() == '0x':
                    v = int(s[2:], 16)
                elif len(s) > 1 and s[0] == '0':
                    v = int(s, 8)
                else:
                    v = int(s, 10)
            except ValueError:
                raise error_at(tok, "bad integer '%s' in #if" % tok.text)
            if v >= 1 << 64:
                raise error_at(tok, "integer '%s' too large for #if" % tok.text)
            return _wrap(v)
        tok = self.t[self.i] if self.i < len(self.t) else self.at
        raise error_at(tok, 'bad #if expression')


def resolve_includes(path):
    """The one include resolver for text: (text, origins). `text` is the source of `path` with
    every `#include "x"` line replaced by the resolved text of x, by the same rules as the
    preprocessor (path relative to the including file, each file once per shader, nested, the
    directive found by the lexer, so an #include inside a comment is no include; every #include
    is followed, whatever conditional it stands in, as in --readable). origins[k] is the
    (file, line) that line k+1 of `text` comes from, so that a compiler's message about the
    resolved text can name the file and line the user edits."""
    seen = set()
    lines = []
    origins = []

    def visit(p, at):
        key = os.path.realpath(p)
        if key in seen:
            return
        seen.add(key)
        text = _read(p, at)
        includes = {}      # physical line of the '#' -> (column, last physical line, target, tok)
        for line in _lines(lex(text, p)):
            if len(line) > 1 and line[0].text == '#' and line[1].text == 'include':
                includes[line[0].line] = (line[0].col, line[-1].line,
                                          _include_path(line, p), line[0])
        phys = text.split('\n')
        if phys and phys[-1] == '':
            phys.pop()
        k = 1
        while k <= len(phys):
            inc = includes.get(k)
            if inc is None:
                lines.append(phys[k - 1])
                origins.append((p, k))
                k += 1
                continue
            col, last, target, tok = inc
            before = phys[k - 1][:col - 1]
            if before.strip():         # the tail of a block comment ending on this line
                lines.append(before)
                origins.append((p, k))
            visit(target, tok)
            k = last + 1

    visit(path, None)
    return ''.join(l + '\n' for l in lines), origins


def preprocess(path, expand=True):
    """expand=True: list of tokens ('dir' tokens for kept directives, ends
    with 'eof').  expand=False: list of logical lines (token lists)."""
    pp = Preprocessor(path, expand)
    out = pp.run()
    if expand:
        last = out[-1] if out else None
        out.append(Token('eof', '', path, last.line if last else 1,
                         last.col if last else 1, True))
    return out
