"""Rewrites that simplify the program itself (tools/glslmin.md lists each with its rule):
constant folding, constant conditions, braces around one statement, inlining of constants
and of single-use locals."""
import struct
from bisect import bisect_right
from decimal import Decimal, localcontext
from fractions import Fraction

from .analyse import Analysis
from .glsl_names import BUILTIN_FUNCTIONS, IMPURE_FUNCTIONS
from .parser import (Assign, Binary, Call, Case, Compound, Declaration, DeclStmt, DoWhile,
                     ExprStmt, Field, For, FuncDef, Ident, If, Index, Jump, Layout, Literal,
                     Node, Postfix, Switch, Ternary, TranslationUnit, TypeRef, Unary, While)
from .printer import print_expr
from .types import Types, literal_type

# built-ins that write through an argument (out/inout parameters or memory operands)
WRITING_BUILTINS = {'modf', 'frexp', 'uaddCarry', 'usubBorrow', 'umulExtended',
                    'imulExtended'} | IMPURE_FUNCTIONS
INT_MIN, INT_MAX, UINT_MAX = -2 ** 31, 2 ** 31 - 1, 2 ** 32 - 1


# ------------------------------------------------------------ tree mapping
def map_children(node, fn):
    """Replaces every child node c of `node` (also inside lists and layout tuples) by fn(c)."""
    for f in node._fields:
        v = getattr(node, f)
        if isinstance(v, Node):
            setattr(node, f, fn(v))
        elif isinstance(v, list):
            for k, x in enumerate(v):
                if isinstance(x, Node):
                    v[k] = fn(x)
                elif isinstance(x, tuple) and len(x) == 2 and isinstance(x[1], Node):
                    v[k] = (x[0], fn(x[1]))


def walk(node):
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, Node):
            yield n
            for f in n._fields:
                stack.append(getattr(n, f))
        elif isinstance(n, (list, tuple)):
            stack.extend(reversed(n))


# ------------------------------------------------------------ constant values
def _f32(fr):
    """fr if it is exactly a normal float32 (or zero), else None."""
    try:
        x = float(fr)
        y = struct.unpack('<f', struct.pack('<f', x))[0]
    except (OverflowError, struct.error):
        return None
    if Fraction(y) != fr or (fr != 0 and abs(fr) < Fraction(1, 2 ** 126)):
        return None
    return fr


def const_value(e):
    """(type, value) of a literal or a negated literal: int/uint as Python ints with GLSL's
    32-bit meaning, float as an exact Fraction (only if the literal is exactly a float32),
    bool as True/False. None for anything else (doubles included)."""
    neg = False
    if isinstance(e, Unary) and e.op == '-' and isinstance(e.e, Literal):
        neg, e = True, e.e
    if not isinstance(e, Literal):
        return None
    t = literal_type(e.text)
    if t == 'bool':
        return None if neg else ('bool', e.text == 'true')
    if t == 'double':
        return None
    if t == 'float':
        text = e.text.rstrip('fF')
        v = _f32(Fraction(Decimal(text)))
        if v is None:
            return None
        return 'float', -v if neg else v
    from .rewrite import int_value
    v, _ = int_value(e.text)
    if t == 'int':
        if v > INT_MAX:
            v -= 2 ** 32          # 0xffffffff is -1 as an int
        v = -v if neg else v
        return ('int', v) if INT_MIN <= v <= INT_MAX else None
    return None if neg else ('uint', v)


def make_literal(t, v):
    from .rewrite import shortest_float
    if t == 'bool':
        return Literal('true' if v else 'false')
    if t == 'float':
        with localcontext() as ctx:
            ctx.prec = 200
            d = Decimal(abs(v.numerator)) / Decimal(v.denominator)
        lit = Literal(shortest_float(d))
        return Unary('-', lit) if v < 0 else lit
    text = '%d%s' % (abs(v), 'u' if t == 'uint' else '')
    return Unary('-', Literal(text)) if v < 0 else Literal(text)


def _arith(op, t, a, b):
    """a op b for two constants of type t, or None where the result is not exact or could
    differ from what a GPU computes (overflow, negative operands of / and %, zero results of
    float * and / whose sign we cannot know, results a float32 cannot hold)."""
    if op in ('<', '>', '<=', '>=') and t != 'bool':
        return 'bool', {'<': a < b, '>': a > b, '<=': a <= b, '>=': a >= b}[op]
    if op in ('==', '!='):
        return 'bool', (a == b) == (op == '==')
    if t == 'bool':
        if op in ('&&', '||', '^^'):
            return 'bool', {'&&': a and b, '||': a or b, '^^': a != b}[op]
        return None
    if t == 'float':
        if a == 0 or b == 0:
            return None               # signed zeros: leave them to the compiler
        if op == '+':
            r = a + b
        elif op == '-':
            r = a - b
        elif op == '*':
            r = a * b
        elif op == '/':
            r = a / b
        else:
            return None
        if r == 0:
            return None
        r = _f32(r)
        return None if r is None else ('float', r)
    lo, hi = (INT_MIN, INT_MAX) if t == 'int' else (0, UINT_MAX)
    if op in ('/', '%', '>>', '&', '|', '^') and (a < 0 or b < 0):
        return None
    if op == '+':
        r = a + b
    elif op == '-':
        r = a - b
    elif op == '*':
        r = a * b
    elif op in ('/', '%'):
        if b == 0:
            return None
        r = a // b if op == '/' else a % b
    elif op in ('<<', '>>'):
        if not 0 <= b < 32 or a < 0:
            return None
        r = a << b if op == '<<' else a >> b
    elif op == '&':
        r = a & b
    elif op == '|':
        r = a | b
    elif op == '^':
        r = a ^ b
    else:
        return None
    return (t, r) if lo <= r <= hi else None


def pure(e, analysis):
    return not analysis.has_side_effects(e)


class Folder:
    """Constant folding of expressions and of conditions; returns the number of rewrites."""

    def __init__(self, analysis):
        self.a = analysis
        self.n = 0

    def expr(self, e):
        map_children(e, self.expr) if not isinstance(e, (Compound,)) else None
        new = self.fold(e)
        if new is not e:
            self.n += 1
        return new

    def fold(self, e):
        if isinstance(e, Unary):
            if e.op == '+' and const_value(e.e) and const_value(e.e)[0] != 'bool':
                return e.e
            if e.op == '!' and isinstance(e.e, Literal) and e.e.text in ('true', 'false'):
                return Literal('false' if e.e.text == 'true' else 'true')
            if e.op == '-' and isinstance(e.e, Unary) and e.e.op == '-' and \
                    const_value(e.e.e) and const_value(e.e.e)[0] != 'bool':
                return e.e.e
            return e
        if isinstance(e, Call) and isinstance(e.fn, TypeRef) and not e.fn.dims and \
                len(e.args) == 1 and e.fn.name in ('float', 'int', 'uint'):
            # float(2) -> 2., int(3) -> 3: a scalar constructor of a literal it holds exactly
            c = const_value(e.args[0])
            t = e.fn.name
            if c is None or c[0] == 'bool':
                return e
            v = c[1]
            if t == 'float' and c[0] in ('int', 'uint') and abs(v) < 2 ** 24:
                new = make_literal('float', Fraction(v)) if v else Literal('0.')
            elif t == c[0]:
                new = e.args[0]
            elif t == 'uint' and c[0] == 'int' and v >= 0:
                new = make_literal('uint', v)
            else:
                return e
            return new if len(print_expr(new)) <= len(print_expr(e)) else e
        if isinstance(e, Ternary):
            c = const_value(e.c)
            if c and c[0] == 'bool':
                return e.a if c[1] else e.b      # the other branch is never evaluated
            return e
        if not isinstance(e, Binary):
            return e
        a, b = const_value(e.l), const_value(e.r)
        if e.op in ('&&', '||'):
            # short circuit: the right side of false&&x / true||x is never evaluated
            if a and a[0] == 'bool':
                return e.r if a[1] == (e.op == '&&') else e.l
            if b and b[0] == 'bool' and b[1] == (e.op == '&&'):
                return e.l                        # x&&true, x||false: x
            if b and b[0] == 'bool' and pure(e.l, self.a):
                return e.r                        # x&&false, x||true, x without effects
            return e
        if a is None or b is None or (a[0] != b[0] and not (
                e.op in ('<<', '>>') and {a[0], b[0]} <= {'int', 'uint'})):
            return e              # (a shift's count may be int or uint; the left side types it)
        r = _arith(e.op, a[0], a[1], b[1])
        if r is None:
            return e
        new = make_literal(*r)
        # a condition folds whatever its length: it decides branches, which fold further
        return new if r[0] == 'bool' or len(print_expr(new)) <= len(print_expr(e)) else e

    # -- statements --------------------------------------------------------------
    def stmt(self, s):
        """Folded statement; ExprStmt(None) where nothing remains."""
        if isinstance(s, Compound):
            s.stmts = self.stmts(s.stmts)
            return s
        if isinstance(s, If):
            s.cond = self.expr(s.cond)
            c = const_value(s.cond)
            if c and c[0] == 'bool':
                self.n += 1
                branch = s.then if c[1] else s.els
                return self.stmt(branch) if branch is not None else ExprStmt(None, tok=s.tok)
            s.then = self.body(s.then)
            if s.els is not None:
                s.els = self.body(s.els)
            if isinstance(s.els, ExprStmt) and s.els.expr is None:
                s.els = None
            return s
        if isinstance(s, While):
            s.cond = self.expr(s.cond)
            s.body = self.body(s.body)
            c = const_value(s.cond)
            if c == ('bool', False):
                self.n += 1
                return ExprStmt(None, tok=s.tok)
            return s
        if isinstance(s, For):
            s.init = self.stmt(s.init)
            if s.cond is not None:
                s.cond = self.expr(s.cond)
            if s.step is not None:
                s.step = self.expr(s.step)
            s.body = self.body(s.body)
            return s
        if isinstance(s, DoWhile):
            s.body = self.body(s.body)
            s.cond = self.expr(s.cond)
            return s
        if isinstance(s, Switch):
            s.expr = self.expr(s.expr)
            s.body.stmts = self.stmts(s.body.stmts)
            return s
        if isinstance(s, (ExprStmt, Jump, Case)):
            map_children(s, self.expr)
            return s
        if isinstance(s, DeclStmt):
            self.declaration(s.decl)
            return s
        return s

    def body(self, s):
        """A loop or if body: braces around a single statement dropped (a lone declaration
        keeps them: it would change scope)."""
        s = self.stmt(s)
        while isinstance(s, Compound) and len(s.stmts) == 1 and \
                not isinstance(s.stmts[0], (DeclStmt, Case)):
            self.n += 1
            s = s.stmts[0]
        # {a=x;b=y;} -> a=x,b=y; : the comma operator evaluates left to right, and an
        # assignment or ++/-- is never void (a call might be, so calls are not joined)
        if isinstance(s, Compound) and len(s.stmts) > 1 and all(
                isinstance(x, ExprStmt) and isinstance(x.expr, (Assign, Postfix)) or
                isinstance(x, ExprStmt) and isinstance(x.expr, Unary) and
                x.expr.op in ('++', '--') for x in s.stmts):
            e = s.stmts[0].expr
            for x in s.stmts[1:]:
                e = Binary(',', e, x.expr, tok=x.tok)
            self.n += 1
            return ExprStmt(e, tok=s.tok)
        return s

    def stmts(self, lst):
        out = []
        for s in lst:
            s = self.stmt(s)
            if isinstance(s, ExprStmt) and s.expr is None:
                continue                          # an empty statement in a list
            if isinstance(s, Compound) and not any(isinstance(x, (DeclStmt, Case))
                                                   for x in s.stmts):
                self.n += 1                       # a block without declarations: its
                out.extend(s.stmts)               # statements stand in the list as well
                continue
            out.append(s)
        return out

    def declaration(self, d):
        map_children(d.type, self.expr)
        for q in d.type.quals:
            if isinstance(q, Layout):
                q.items = [(n, self.expr(v) if v is not None else None) for n, v in q.items]
        for dc in d.decls:
            dc.dims = [self.expr(x) if x is not None else None for x in dc.dims]
            if dc.init is not None:
                dc.init = self.expr(dc.init)

    def unit(self, tu):
        from .parser import Block, QualDecl
        for it in tu.items:
            if isinstance(it, FuncDef):
                if it.body is not None:
                    it.body.stmts = self.stmts(it.body.stmts)
                for p in it.params:
                    p.dims = [self.expr(x) if x is not None else None for x in p.dims]
            elif isinstance(it, Declaration):
                self.declaration(it)
            elif isinstance(it, (Block, QualDecl)):
                for q in it.quals:
                    if isinstance(q, Layout):
                        q.items = [(n, self.expr(v) if v is not None else None)
                                   for n, v in q.items]
        return self.n


def fold_constants(tu, keep=()):
    return Folder(Analysis(tu, keep)).unit(tu)


# ------------------------------------------------------------ writes and reads
def lvalue_base(e):
    while isinstance(e, (Field, Index)):
        e = e.e
    return e.name if isinstance(e, Ident) else None


def effects(node, analysis_syms):
    """(names written, calls a user function or a built-in with effects) within node."""
    written = set()
    calls = False
    for n in walk(node):
        if isinstance(n, Assign):
            written.add(lvalue_base(n.l))
        elif isinstance(n, (Unary, Postfix)) and n.op in ('++', '--'):
            written.add(lvalue_base(n.e))
        elif isinstance(n, Call) and isinstance(n.fn, Ident):
            user = id(n.fn) in analysis_syms or n.fn.name not in BUILTIN_FUNCTIONS
            if user or n.fn.name in WRITING_BUILTINS:
                calls = True
                for x in n.args:              # out/inout arguments
                    written.add(lvalue_base(x))
    written.discard(None)
    return written, calls


def _lvalue_positions(node):
    """ids of the Ident nodes under `node` that stand where a value is written."""
    out = set()
    for n in walk(node):
        targets = []
        if isinstance(n, Assign):
            targets.append(n.l)
        elif isinstance(n, (Unary, Postfix)) and n.op in ('++', '--'):
            targets.append(n.e)
        elif isinstance(n, Call) and isinstance(n.fn, Ident) and (
                n.fn.name not in BUILTIN_FUNCTIONS or n.fn.name in WRITING_BUILTINS or
                n.fn.name.startswith('interpolateAt')):
            targets.extend(n.args)
        for t in targets:
            while isinstance(t, (Field, Index)):
                t = t.e
            if isinstance(t, Ident):
                out.add(id(t))
    return out


# ------------------------------------------------------------ inlining
class Parents:
    """Where each node stands (parent, field, index in a list or None), for replacing it."""

    def __init__(self, root):
        self.at = {}
        for n in walk(root):
            for f in n._fields:
                v = getattr(n, f)
                if isinstance(v, Node):
                    self.at[id(v)] = (n, f, None, False)
                elif isinstance(v, list):
                    for k, x in enumerate(v):
                        if isinstance(x, Node):
                            self.at[id(x)] = (n, f, k, False)
                        elif isinstance(x, tuple) and len(x) == 2 and isinstance(x[1], Node):
                            self.at[id(x[1])] = (n, f, k, True)

    def replace(self, old, new):
        n, f, k, in_tuple = self.at[id(old)]
        if k is None:
            setattr(n, f, new)
        elif in_tuple:
            lst = getattr(n, f)
            lst[k] = (lst[k][0], new)
        else:
            getattr(n, f)[k] = new
        self.at[id(new)] = (n, f, k, in_tuple)


def _copy(e):
    if isinstance(e, Unary):
        return Unary(e.op, _copy(e.e), tok=e.tok)
    return Literal(e.text, tok=e.tok)


_PLAIN_QUALS = {'const', 'highp', 'mediump', 'lowp'}


def inline_constants(tu, keep=()):
    """Variables whose initializer is a literal and that are never written: every use gets
    the literal when that is not longer (always for one use); the declaration then has no
    use left and remove_dead takes it."""
    a = Analysis(tu, keep)
    lvalues = _lvalue_positions(tu)
    parents = None
    n = 0
    for s in a.symbols:
        if s.kind != 'var' or not s.renamable or s.name in keep or len(s.refs) < 2:
            continue
        d, dc = s.decl, s.refs[0]
        if not isinstance(d, Declaration) or dc.init is None or dc.dims or d.type.dims or \
                not isinstance(d.type.name, str):
            continue
        if any(not isinstance(q, str) for q in d.type.quals) or \
                set(d.type.quals) - _PLAIN_QUALS:
            continue
        if not s.removable or (s.func is None and not a.has_entry):
            continue
        uses = s.refs[1:]
        if any(id(r) in lvalues for r in uses) or not all(isinstance(r, Ident) for r in uses):
            continue
        lit = dc.init
        inner = lit.e if isinstance(lit, Unary) and lit.op == '-' else lit
        if not isinstance(inner, Literal) or literal_type(inner.text) != d.type.name:
            continue
        length = len(print_expr(lit))
        # Compressed, a repeated literal costs a match of a few bytes and the declaration
        # ',x=lit' its whole length: up to three uses the literal wins; beyond, only a short
        # one does
        if len(uses) > 3 and len(uses) * (length - 1) > 3 + length:
            continue
        if parents is None:
            parents = Parents(tu)
        for u in uses:
            parents.replace(u, _copy(lit))
        n += 1
    return n


def _per_node(fn):
    """fn(node), computed once per node for one SingleUse pass. What it caches (an expression's
    type, whether it has effects) does not change when a local inside the expression is
    replaced by its initializer, which has the local's type and no effect; without the cache a
    chain of locals each read by the next (`float b=a+1.;float c=b+1.;...`) grows one
    expression that every later candidate types again: quadratic time (issue 16.4)."""
    seen = {}

    def cached(node):
        hit = seen.get(id(node))
        if hit is not None and hit[0] is node:
            return hit[1]
        value = fn(node)
        seen[id(node)] = (node, value)   # the node is held, so its id is never reused
        return value
    return cached


class SingleUse:
    """Inlining of locals used once (see tools/glslmin.md for the conditions)."""

    def __init__(self, tu, keep):
        self.tu = tu
        self.keep = set(keep)
        self.a = Analysis(tu, keep)
        self.a.has_side_effects = _per_node(self.a.has_side_effects)
        self.types = Types(self.a)
        self.types._type = _per_node(self.types._type)
        # Per declarator, the identifier nodes its initializer holds, kept up to date as
        # initializers move (so that a grown initializer is not walked again), and for each
        # identifier node the declarator whose initializer holds it.
        self.idents = {}
        self.where_dc = {}
        self.sym_ids = {}
        for s in self.a.symbols:
            for r in s.refs:
                self.sym_ids[id(r)] = s
        self.funcs = {k for k, s in self.sym_ids.items() if s.kind == 'func'}
        self.lvalues = _lvalue_positions(tu)
        self.parents = Parents(tu)
        self.removed = set()
        self.n = 0

    def run(self):
        for it in self.tu.items:
            if isinstance(it, FuncDef) and it.body is not None:
                for node in list(walk(it.body)):
                    if isinstance(node, Compound):
                        self.block(node.stmts)
        if self.n:
            for node in walk(self.tu):
                if isinstance(node, Compound):
                    node.stmts = [s for s in node.stmts if not (
                        isinstance(s, DeclStmt) and s.decl.decls and
                        all(id(dc) in self.removed for dc in s.decl.decls))]
                    for s in node.stmts:
                        if isinstance(s, DeclStmt):
                            s.decl.decls = [dc for dc in s.decl.decls
                                            if id(dc) not in self.removed]
        return self.n

    def block(self, lst):
        # what each statement of the list does, for the checks between a declaration and
        # its use: indices of the statements that write or declare each name, that call a
        # function with effects, and that are not plain declarations or expressions
        where = {}              # id(Ident node) -> index of the statement holding it
        writes, declares, calls, barriers = {}, {}, [], []
        for k, s in enumerate(lst):
            for n in walk(s):
                if isinstance(n, Ident):
                    where[id(n)] = k
            if isinstance(s, DeclStmt):
                for dc in s.decl.decls:
                    if dc.init is not None:
                        for n in walk(dc.init):
                            if isinstance(n, Ident):
                                self.where_dc[id(n)] = dc
            if not isinstance(s, (DeclStmt, ExprStmt)):
                barriers.append(k)
                continue
            w, c = effects(s, self.funcs)
            for name in w:
                writes.setdefault(name, []).append(k)
            if c:
                calls.append(k)
            if isinstance(s, DeclStmt):
                for dc in s.decl.decls:
                    declares.setdefault(dc.name, []).append(k)
        for i, s in enumerate(lst):
            if isinstance(s, DeclStmt):
                for pos, dc in enumerate(s.decl.decls):
                    self.candidate(lst, i, pos, dc, where, writes, declares, calls, barriers)

    def candidate(self, lst, i, pos, dc, where, writes, declares, calls, barriers):
        s = self.sym_ids.get(id(dc))
        if s is None or s.kind != 'var' or s.func is None or not s.renamable or \
                s.name in self.keep or len(s.refs) != 2:
            return
        d = lst[i].decl
        if dc.init is None or dc.dims or d.type.dims or not isinstance(d.type.name, str):
            return
        if any(not isinstance(q, str) for q in d.type.quals) or \
                set(d.type.quals) - _PLAIN_QUALS:
            return
        use = s.refs[1]
        if not isinstance(use, Ident) or id(use) in self.lvalues:
            return
        e = dc.init
        if self.a.has_side_effects(e) or self.types.type_of(e) != d.type.name:
            return
        j = where.get(id(use))
        if j is None or j < i:
            return
        idents = self.init_idents(dc)
        reads = {n.name for n in idents}
        nonlocal_reads = any(self.sym_ids.get(id(n)) is None or
                             self.sym_ids[id(n)].func is None for n in idents)
        for n in idents:              # a pure user function may read globals
            f = self.sym_ids.get(id(n))
            if f is not None and f.kind == 'func':
                reads |= self.a.function_reads(f)
        # between the declaration and the use: the later declarators of the same
        # declaration (without effects, declaring no name the initializer reads)...
        same = d.decls
        upto = len(same)
        if j == i:
            upto = next((k for k, x in enumerate(same) if k > pos and x.init is not None and
                         self.where_dc.get(id(use)) is x), None)
            if upto is None:
                return
        for x in same[pos + 1:upto]:
            if id(x) in self.removed:
                continue
            if x.name in reads or (x.init is not None and self.a.has_side_effects(x.init)):
                return
        if j > i:
            # ...the statements strictly between: plain declarations and expressions that
            # write no name the initializer reads, declare none, and call nothing with
            # effects if it reads a global...
            if _any_between(barriers, i, j):
                return
            if nonlocal_reads and _any_between(calls, i, j):
                return
            for name in reads:
                if _any_between(writes.get(name, ()), i, j) or \
                        _any_between(declares.get(name, ()), i, j):
                    return
            # ...and in the statement of the use, nothing with an effect evaluated first
            if not self.use_statement_ok(lst[j], use, reads):
                return
        into = self.where_dc.get(id(use))
        if into is not None:
            held = self.init_idents(into)   # (before the move: the list as it was)
        self.parents.replace(use, e)
        if into is not None:
            held[:] = [n for n in held if n is not use] + idents
        for n in idents:
            self.where_dc[id(n)] = into
            where[id(n)] = j
        self.removed.add(id(dc))
        self.n += 1

    def init_idents(self, dc):
        hit = self.idents.get(id(dc))
        if hit is None or hit[0] is not dc:
            hit = self.idents[id(dc)] = (dc, [n for n in walk(dc.init) if isinstance(n, Ident)])
        return hit[1]

    def use_statement_ok(self, st, use, reads):
        fx = self.a.has_side_effects
        if isinstance(st, ExprStmt):
            e = st.expr
            if isinstance(e, Assign):
                return not fx(e.r) and not any(fx(p) for p in _index_parts(e.l))
            return e is not None and not fx(e)
        if isinstance(st, Jump):
            return st.kind == 'return' and st.expr is not None and not fx(st.expr)
        if isinstance(st, If):
            return _contains(st.cond, use) and not fx(st.cond)
        if isinstance(st, Switch):
            return _contains(st.expr, use) and not fx(st.expr)
        if isinstance(st, DeclStmt):
            for x in st.decl.decls:
                if x.init is not None and fx(x.init):
                    return False
                if x.init is not None and self.where_dc.get(id(use)) is x:
                    return True
                if x.name in reads:
                    return False          # would capture a name the initializer reads
            return False
        return False


def _contains(e, node):
    return any(n is node for n in walk(e))


def _index_parts(lhs):
    """The expressions evaluated inside an assignment target (its indices)."""
    parts = []
    while isinstance(lhs, (Field, Index)):
        if isinstance(lhs, Index):
            parts.append(lhs.i)
        lhs = lhs.e
    return parts


def inline_single_use(tu, keep=()):
    return SingleUse(tu, keep).run()


def _any_between(sorted_indices, i, j):
    k = bisect_right(sorted_indices, i)
    return k < len(sorted_indices) and sorted_indices[k] < j
