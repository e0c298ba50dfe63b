"""Minimal-whitespace printer.

Emits a token list from the AST; parentheses only where precedence or
associativity needs them; a space only between two tokens that would
otherwise lex differently; preprocessor lines on their own lines.
"""
import re

from .lexer import split_tokens
from .parser import (Assign, Binary, Block, Call, Case, Compound, Declaration,
                     DeclStmt, Directive, DoWhile, ExprStmt, Field, For, FuncDef,
                     Ident, If, Index, InitList, Jump, Layout, Literal, Postfix,
                     Precision, QualDecl, StructDef, Switch, Ternary, TypeRef,
                     Unary, While, BINARY_PREC)

NL = object()     # marker: a newline must be here

_space_cache = {}


_IDENT_RE = re.compile(r'[A-Za-z_][A-Za-z0-9_]*\Z')


def need_space(a, b):
    # whether a space is needed depends on an identifier only through its being one: one
    # cache entry for all identifiers keeps the cache small and the lexer out of the loop
    key = ('a' if _IDENT_RE.match(a) else a, 'a' if _IDENT_RE.match(b) else b)
    r = _space_cache.get(key)
    if r is None:
        try:
            r = split_tokens(key[0] + key[1]) != split_tokens(key[0]) + split_tokens(key[1])
        except Exception:
            r = True
        _space_cache[key] = r
    return r


def join(tokens):
    out = []
    prev = None
    for t in tokens:
        if t is NL:
            if out and out[-1] != '\n':
                out.append('\n')
            prev = None
            continue
        if prev is not None and need_space(prev, t):
            out.append(' ')
        out.append(t)
        prev = t
    text = ''.join(out)
    if text and not text.endswith('\n'):
        text += '\n'
    return text


def prec(e):
    if isinstance(e, Binary):
        return 1 if e.op == ',' else BINARY_PREC[e.op]
    if isinstance(e, Assign):
        return 2
    if isinstance(e, Ternary):
        return 3
    if isinstance(e, Unary):
        return 15
    if isinstance(e, (Postfix, Call, Index, Field)):
        return 16
    return 17


class Printer:
    def __init__(self):
        self.out = []

    def emit(self, *toks):
        self.out.extend(toks)

    # -- expressions ---------------------------------------------------------------
    def expr(self, e, need=1):
        if prec(e) < need:
            self.emit('(')
            self.expr(e, 1)
            self.emit(')')
            return
        if isinstance(e, Ident):
            self.emit(e.name)
        elif isinstance(e, Literal):
            self.emit(e.text)
        elif isinstance(e, Binary):
            p = prec(e)
            self.expr(e.l, p)
            self.emit(e.op)
            self.expr(e.r, p + 1)
        elif isinstance(e, Assign):
            self.expr(e.l, 15)
            self.emit(e.op)
            self.expr(e.r, 2)
        elif isinstance(e, Ternary):
            self.expr(e.c, 4)
            self.emit('?')
            self.expr(e.a, 2)
            self.emit(':')
            self.expr(e.b, 3)
        elif isinstance(e, Unary):
            self.emit(e.op)
            self.expr(e.e, 15)
        elif isinstance(e, Postfix):
            self.operand(e.e)
            self.emit(e.op)
        elif isinstance(e, Index):
            self.operand(e.e)
            self.emit('[')
            self.expr(e.i, 1)
            self.emit(']')
        elif isinstance(e, Field):
            self.operand(e.e)
            self.emit('.', e.name)
        elif isinstance(e, Call):
            if isinstance(e.fn, TypeRef):
                self.emit(e.fn.name)
                self.dims(e.fn.dims)
            else:
                self.expr(e.fn, 16)
            self.emit('(')
            for k, a in enumerate(e.args):
                if k:
                    self.emit(',')
                self.expr(a, 2)
            self.emit(')')
        elif isinstance(e, InitList):
            self.emit('{')
            for k, a in enumerate(e.items):
                if k:
                    self.emit(',')
                self.expr(a, 2)
            self.emit('}')
        else:
            raise TypeError('cannot print %r' % (e,))

    def operand(self, e):
        # postfix operand; a literal gets parentheses ("1..x" would mislex)
        if isinstance(e, Literal):
            self.emit('(', e.text, ')')
        else:
            self.expr(e, 16)

    def dims(self, dims):
        for d in dims:
            self.emit('[')
            if d is not None:
                self.expr(d, 1)
            self.emit(']')

    # -- declarations ----------------------------------------------------------------
    def quals(self, quals):
        for q in quals:
            if isinstance(q, Layout):
                self.emit('layout', '(')
                for k, (n, v) in enumerate(q.items):
                    if k:
                        self.emit(',')
                    self.emit(n)
                    if v is not None:
                        self.emit('=')
                        self.expr(v, 2)
                self.emit(')')
            else:
                self.emit(q)

    def type_spec(self, ty):
        self.quals(ty.quals)
        if isinstance(ty.name, StructDef):
            sd = ty.name
            self.emit('struct')
            if sd.name:
                self.emit(sd.name)
            self.emit('{')
            for m in sd.members:
                self.declaration(m)
            self.emit('}')
        else:
            self.emit(ty.name)
        self.dims(ty.dims)

    def declaration(self, d):
        self.type_spec(d.type)
        for k, dc in enumerate(d.decls):
            if k:
                self.emit(',')
            self.emit(dc.name)
            self.dims(dc.dims)
            if dc.init is not None:
                self.emit('=')
                self.expr(dc.init, 2)
        self.emit(';')

    def external(self, it):
        if isinstance(it, Directive):
            self.emit(NL, it.text, NL)
        elif isinstance(it, Precision):
            self.emit('precision', it.prec, it.type, ';')
        elif isinstance(it, QualDecl):
            self.quals(it.quals)
            for k, n in enumerate(it.names):
                if k:
                    self.emit(',')
                self.emit(n)
            self.emit(';')
        elif isinstance(it, Block):
            self.quals(it.quals)
            self.emit(it.name, '{')
            for m in it.members:
                self.declaration(m)
            self.emit('}')
            if it.inst:
                self.emit(it.inst)
                self.dims(it.inst_dims)
            self.emit(';')
        elif isinstance(it, Declaration):
            self.declaration(it)
        elif isinstance(it, FuncDef):
            self.type_spec(it.ret)
            self.emit(it.name, '(')
            for k, p in enumerate(it.params):
                if k:
                    self.emit(',')
                self.type_spec(p.type)
                if p.name:
                    self.emit(p.name)
                    self.dims(p.dims)
            self.emit(')')
            if it.body is None:
                self.emit(';')
            else:
                self.stmt(it.body)
        else:
            raise TypeError('cannot print %r' % (it,))

    # -- statements ------------------------------------------------------------------
    def stmt(self, s):
        if isinstance(s, Compound):
            self.emit('{')
            for x in s.stmts:
                self.stmt(x)
            self.emit('}')
        elif isinstance(s, DeclStmt):
            self.declaration(s.decl)
        elif isinstance(s, ExprStmt):
            if s.expr is not None:
                self.expr(s.expr, 1)
            self.emit(';')
        elif isinstance(s, If):
            self.emit('if', '(')
            self.expr(s.cond)
            self.emit(')')
            then = s.then
            # keep "if(a){if(b)x;}else y;" from becoming a dangling else
            if s.els is not None and _dangles(then):
                then = Compound([then])
            self.stmt(then)
            if s.els is not None:
                self.emit('else')
                self.stmt(s.els)
        elif isinstance(s, For):
            self.emit('for', '(')
            self.stmt(s.init)
            if s.cond is not None:
                self.expr(s.cond)
            self.emit(';')
            if s.step is not None:
                self.expr(s.step)
            self.emit(')')
            self.stmt(s.body)
        elif isinstance(s, While):
            self.emit('while', '(')
            self.expr(s.cond)
            self.emit(')')
            self.stmt(s.body)
        elif isinstance(s, DoWhile):
            self.emit('do')
            self.stmt(s.body)
            self.emit('while', '(')
            self.expr(s.cond)
            self.emit(')', ';')
        elif isinstance(s, Switch):
            self.emit('switch', '(')
            self.expr(s.expr)
            self.emit(')')
            self.stmt(s.body)
        elif isinstance(s, Case):
            if s.expr is None:
                self.emit('default', ':')
            else:
                self.emit('case')
                self.expr(s.expr)
                self.emit(':')
        elif isinstance(s, Jump):
            self.emit(s.kind)
            if s.expr is not None:
                self.expr(s.expr)
            self.emit(';')
        else:
            raise TypeError('cannot print %r' % (s,))


def _dangles(s):
    """True if statement s ends with an if without else (open to an else)."""
    while True:
        if isinstance(s, If):
            if s.els is None:
                return True
            s = s.els
        elif isinstance(s, (For, While)):
            s = s.body
        else:
            return False


def print_tu(tu):
    p = Printer()
    for it in tu.items:
        p.external(it)
    return join(p.out)


def print_expr(e):
    p = Printer()
    p.expr(e)
    return join(p.out).rstrip('\n')
