"""Lexer: GLSL source text -> tokens with file/line/col.

Token kinds: 'id' identifier/keyword, 'num' number literal, 'op' operator or
punctuation, 'str' a "..." string (only meaningful after #include), 'nl' end
of a logical line (the preprocessor needs it), 'eof'.
Comments are dropped; a backslash-newline joins lines; a newline inside a
block comment does not end the logical line (as in C).
"""
import re

from . import GlslError

OPERATORS = [
    '<<=', '>>=',
    '++', '--', '<<', '>>', '<=', '>=', '==', '!=', '&&', '||', '^^',
    '+=', '-=', '*=', '/=', '%=', '&=', '|=', '^=', '##',
    '(', ')', '{', '}', '[', ']', '.', ',', ';', ':', '?', '+', '-', '*',
    '/', '%', '<', '>', '=', '!', '~', '&', '|', '^', '#',
]

_FLOAT = re.compile(
    r'(?:(?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)(?:lf|LF|f|F)?')
_HEX = re.compile(r'0[xX][0-9a-fA-F]+[uU]?')
_INT = re.compile(r'\d+[uU]?')
_IDENT = re.compile(r'[A-Za-z_][A-Za-z0-9_]*')
_SPACE = re.compile(r'[ \t\r\f\v]+')
_DIGITS = frozenset('0123456789')
_WORD = frozenset('abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789')
# Magnitudes a float or double literal can have: beyond them the literal is surely a mistake
# (a double's range is about 1e-324 .. 1.8e308), and its digits are not worth computing with.
_EXP_LIMIT = 400


def _number_problem(t):
    """Why number literal t is not valid GLSL, or None."""
    low = t.lower()
    if low.startswith('0x'):
        digits = low[2:].rstrip('u')
        if len(digits.lstrip('0')) > 8:
            return "integer literal '%s' does not fit in 32 bits" % t
        return None
    if '.' in low or 'e' in low:
        mant, _, exp = low.rstrip('lf').partition('e')
        digits = mant.replace('.', '').lstrip('0')
        if not digits:
            return None                      # zero, whatever its exponent
        point = mant.find('.')
        int_digits = len(mant.replace('.', '')) if point < 0 else point
        try:
            e = int(exp) if exp else 0
        except ValueError:
            return "invalid number literal '%s'" % t
        magnitude = e + int_digits - (len(mant.replace('.', '')) - len(digits))
        if len(digits) > 1000 or not -_EXP_LIMIT < magnitude < _EXP_LIMIT:
            return "floating-point literal '%s' out of range" % (t if len(t) < 40 else t[:37] + '...')
        return None
    body = low.rstrip('u')
    if len(body) > 1 and body[0] == '0':
        if set(body) - set('01234567'):
            return "invalid octal literal '%s' (digits 8 and 9 are not octal)" % t
        if len(body.lstrip('0')) > 11 or int(body, 8) > 0xFFFFFFFF:
            return "integer literal '%s' does not fit in 32 bits" % t
        return None
    if len(body) > 10 or int(body) > 0xFFFFFFFF:
        return "integer literal '%s' does not fit in 32 bits" % (t if len(t) < 40 else t[:37] + '...')
    return None


class Token:
    __slots__ = ('kind', 'text', 'file', 'line', 'col', 'space', 'hide')

    def __init__(self, kind, text, file, line, col, space=False, hide=frozenset()):
        self.kind = kind
        self.text = text
        self.file = file
        self.line = line
        self.col = col
        self.space = space      # whitespace (or line start) right before it
        self.hide = hide        # macro names not to expand (preprocessor)

    def copy(self, **kw):
        t = Token(self.kind, self.text, self.file, self.line, self.col,
                  self.space, self.hide)
        for k, v in kw.items():
            setattr(t, k, v)
        return t

    def __repr__(self):
        return 'Token(%s %r %d:%d)' % (self.kind, self.text, self.line, self.col)


def lex(text, file='<input>', keep_newlines=True):
    """Tokenize `text`. Returns a list of tokens ending with 'eof'."""
    toks = []
    i = 0
    n = len(text)
    line = 1
    col = 1
    space = True
    ops = OPERATORS
    while i < n:
        c = text[i]
        if c == '\n':
            if keep_newlines:
                toks.append(Token('nl', '\n', file, line, col, space))
            i += 1
            line += 1
            col = 1
            space = True
            continue
        if c == '\\' and text.startswith('\n', i + 1):
            i += 2
            line += 1
            col = 1
            continue
        if c == '\\' and text.startswith('\r\n', i + 1):
            i += 3
            line += 1
            col = 1
            continue
        m = _SPACE.match(text, i)
        if m:
            col += m.end() - i
            i = m.end()
            space = True
            continue
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            col += j - i
            i = j
            space = True
            continue
        if text.startswith('/*', i):
            j = text.find('*/', i + 2)
            if j < 0:
                raise GlslError(file, line, col, 'unterminated comment')
            body = text[i:j + 2]
            nls = body.count('\n')
            if nls:
                line += nls
                col = len(body) - body.rfind('\n')
            else:
                col += len(body)
            i = j + 2
            space = True
            continue
        start_col = col
        # GLSL's character set is ASCII: str.isdigit/isalpha would also take '²' or 'ö'
        if c in _DIGITS or (c == '.' and i + 1 < n and text[i + 1] in _DIGITS):
            m = _HEX.match(text, i) or _FLOAT.match(text, i) or _INT.match(text, i)
            t = m.group(0)
            j = m.end()
            if j < n and text[j] in _WORD:
                raise GlslError(file, line, start_col,
                                "invalid number literal '%s'" % (t + text[j]))
            problem = _number_problem(t)
            if problem:
                raise GlslError(file, line, start_col, problem)
            toks.append(Token('num', t, file, line, start_col, space))
        elif c in _WORD:
            m = _IDENT.match(text, i)
            t = m.group(0)
            toks.append(Token('id', t, file, line, start_col, space))
        elif c == '"':
            j = text.find('"', i + 1)
            k = text.find('\n', i + 1)
            if j < 0 or (0 <= k < j):
                raise GlslError(file, line, col, 'unterminated string')
            t = text[i:j + 1]
            toks.append(Token('str', t, file, line, start_col, space))
        else:
            for op in ops:
                if text.startswith(op, i):
                    t = op
                    break
            else:
                shown = c if ' ' < c <= '~' else 'U+%04X' % ord(c)
                raise GlslError(file, line, col, "unexpected character '%s'" % shown)
            toks.append(Token('op', t, file, line, start_col, space))
        i += len(t)
        col += len(t)
        space = False
    toks.append(Token('eof', '', file, line, col, True))
    return toks


def split_tokens(text):
    """Texts of the tokens of `text` (no newlines, no eof); used by the printer."""
    return [t.text for t in lex(text, keep_newlines=False)[:-1]]
