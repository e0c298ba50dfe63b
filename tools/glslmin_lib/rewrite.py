"""AST rewrites: literal shortening, constructor shortening, dead-code
removal, declaration merging, prototype parameter names."""
import struct
from decimal import Decimal, localcontext
from fractions import Fraction

from .analyse import Analysis
from .glsl_names import FLOAT_CTORS, VEC_CTORS
from .parser import (Call, Compound, Declaration, DeclStmt, FuncDef, Layout,
                     Literal, Node, StructDef, TypeRef, Unary, TranslationUnit)
from .printer import Printer


# ------------------------------------------------------------------ walking
def walk(node):
    """Yield every Node under `node` (depth first, node included)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, Node):
            yield n
            for f in n._fields:
                stack.append(getattr(n, f))
        elif isinstance(n, (list, tuple)):
            stack.extend(reversed(n))


# ------------------------------------------------------- number literals
def shortest_float(d):
    """Shortest GLSL spelling of the non-negative Decimal d, exactly equal."""
    if d == 0:
        return '0.'
    with localcontext() as ctx:
        # exact: the lexer bounds a literal to 1000 digits and exponents to a few hundred
        ctx.prec, ctx.Emax, ctx.Emin = 2000, 10 ** 6, -10 ** 6
        _, digits, exp = d.normalize().as_tuple()
    s = ''.join(map(str, digits))
    if exp >= 0:
        pos = s + '0' * exp + '.'
    else:
        k = len(s) + exp
        pos = s[:k] + '.' + s[k:] if k > 0 else '.' + '0' * (-k) + s
    sci = '%se%d' % (s, exp)
    return sci if len(sci) < len(pos) else pos


def _f32_bits(x):
    return struct.unpack('<I', struct.pack('<f', x))[0]


def _f32_from_bits(b):
    return struct.unpack('<f', struct.pack('<I', b))[0]


def float32_of(q):
    """The float32 a literal of exact value q (a Fraction) denotes, if every compiler agrees
    on it: the correctly rounded value (as strtof gives it) equals the value through a double
    (strtod, then a cast), and q is not halfway between two floats. None otherwise, and for
    zero, subnormals, overflow."""
    try:
        y = struct.unpack('<f', struct.pack('<f', float(q)))[0]
    except (OverflowError, struct.error):
        return None
    if y == 0 or abs(y) < 2.0 ** -126 or y != y or abs(y) == float('inf'):
        return None
    b = _f32_bits(abs(y))
    if b + 1 >= 0x7f800000:
        return None
    up, down = Fraction(_f32_from_bits(b + 1)), Fraction(_f32_from_bits(b - 1))
    a = abs(q)
    fy = Fraction(abs(y))
    # strictly nearer to y than to either neighbour: direct rounding gives y as well
    if not (abs(a - fy) < abs(a - up) and abs(a - fy) < abs(a - down)):
        return None
    return y


def shortest_float32(text):
    """The shortest spelling of a float (not double) literal that denotes the same float32
    for every compiler (see float32_of), or None to keep the exact decimal."""
    d, suffix = float_value(text)
    if suffix:
        return None
    q = Fraction(d)
    y = float32_of(q)
    if y is None:
        return None
    with localcontext() as ctx:
        ctx.prec = 60
        exact = Decimal(abs(y))
        best = None
        for digits in range(1, 10):
            ctx.prec = digits
            base = +exact                  # rounded to `digits` significant digits
            step = Decimal(1).scaleb(base.adjusted() - digits + 1)
            for cand in (base, base - step, base + step):
                if cand <= 0:
                    continue
                # the cheap test (through a double) first, the exact one only if it passes
                if struct.unpack('<f', struct.pack('<f', float(cand)))[0] == abs(y) and \
                        float32_of(Fraction(cand)) == abs(y):
                    text_c = shortest_float(cand)
                    if best is None or len(text_c) < len(best):
                        best = text_c
            if best is not None:
                return best
    return None


def is_float_literal(text):
    t = text.lower()
    return not t.startswith('0x') and ('.' in t or 'e' in t)


def float_value(text):
    """(Decimal value, suffix) of a float literal; suffix '' or 'lf'."""
    t = text
    suffix = ''
    if t[-2:].lower() == 'lf':
        t, suffix = t[:-2], 'lf'
    elif t[-1:] in 'fF':
        t = t[:-1]
    return Decimal(t), suffix


def int_value(text):
    """(int value, unsigned) of an integer literal."""
    t = text
    unsigned = t[-1:] in 'uU'
    if unsigned:
        t = t[:-1]
    if t[:2].lower() == '0x':
        return int(t[2:], 16), unsigned
    if len(t) > 1 and t[0] == '0':
        return int(t, 8), unsigned
    return int(t), unsigned


def shorten_number(text):
    if text in ('true', 'false'):
        return text
    if is_float_literal(text):
        d, suffix = float_value(text)
        exact = shortest_float(d) + suffix
        short = shortest_float32(text)
        return short if short is not None and len(short) < len(exact) else exact
    v, unsigned = int_value(text)
    u = 'u' if unsigned else ''
    cands = ['0x%x%s' % (v, u)]
    if v <= (0xFFFFFFFF if unsigned else 0x7FFFFFFF):
        cands.append('%d%s' % (v, u))
    best = min(cands, key=lambda c: (len(c), not c[0].isdigit() or c.startswith('0x')))
    return best if len(best) <= len(text) else text


def shorten_literals(tu):
    n = 0
    for node in walk(tu):
        if isinstance(node, Literal):
            new = shorten_number(node.text)
            if new != node.text:
                node.text = new
                n += 1
    return n


# ------------------------------------------------- constructor shortening
def _lit(e):
    """The literal inside e (e or -e), or None."""
    if isinstance(e, Literal):
        return e
    if isinstance(e, Unary) and e.op == '-' and isinstance(e.e, Literal):
        return e.e
    return None


def _same_scalar(a, b):
    la, lb = _lit(a), _lit(b)
    if la is None or lb is None or isinstance(a, Unary) != isinstance(b, Unary):
        return False
    return la.text == lb.text


def shorten_constructors(tu):
    n = 0
    for node in walk(tu):
        if not (isinstance(node, Call) and isinstance(node.fn, TypeRef)) or node.fn.dims:
            continue
        name = node.fn.name
        size = VEC_CTORS.get(name)
        if size and len(node.args) == size > 1 and \
                all(_same_scalar(node.args[0], a) for a in node.args[1:]):
            node.args = node.args[:1]
            n += 1
        if name in FLOAT_CTORS:
            for a in node.args:
                lit = _lit(a)
                if lit is None or not is_float_literal(lit.text):
                    continue
                d, suffix = float_value(lit.text)
                limit = 2 ** 53 if (suffix or name.startswith('d')) else 2 ** 24
                if d == d.to_integral_value() and abs(d) < limit:
                    s = str(int(d))
                    if len(s) <= len(lit.text):
                        lit.text = s
                        n += 1
    return n


# ----------------------------------------------------------- dead code
def remove_dead(tu, keep=()):
    """Remove unused functions, globals, locals and struct types; repeat to a
    fixpoint. Returns the number of removed items."""
    removed = 0
    while True:
        a = Analysis(tu, keep)
        live = a.live()
        dead = set()
        for s in a.symbols:
            if s in live:
                continue
            if s.kind == 'func':
                if a.has_entry and s.removable:
                    for f in s.decl:
                        dead.add(id(f))
            elif s.kind == 'var' and s.removable:
                if s.func is None and not a.has_entry:
                    continue
                dead.add(id(s.refs[0]))
            elif s.kind == 'struct' and s.renamable and a.has_entry:
                dead.add(id(s.sd))
        count = 0
        before = len(tu.items)
        tu.items = [it for it in tu.items if id(it) not in dead]
        count += before - len(tu.items)
        for lst in statement_lists(tu):
            for i in range(len(lst) - 1, -1, -1):
                it = lst[i]
                d = it.decl if isinstance(it, DeclStmt) else it
                if not isinstance(d, Declaration):
                    continue
                had = len(d.decls)
                d.decls = [dc for dc in d.decls if id(dc) not in dead]
                count += had - len(d.decls)
                if not d.decls and (had or id(d.type.name) in dead):
                    if had == 0 or not _defines_struct(d):
                        del lst[i]
                        count += had == 0
        if count == 0:
            return removed
        removed += count


def _defines_struct(d):
    return isinstance(d.type.name, StructDef)


# ---------------------------------------------------- declaration merging
def _type_key(ty):
    p = Printer()
    p.type_spec(ty)
    return tuple(p.out)


def _mergeable(d):
    if not isinstance(d, Declaration) or not d.decls:
        return False
    if isinstance(d.type.name, StructDef):
        return False
    for q in d.type.quals:
        if isinstance(q, Layout) and {n for n, _ in q.items} & {
                'location', 'binding', 'offset', 'index', 'component', 'set',
                'xfb_offset', 'xfb_buffer'}:
            return False
    return True


def statement_lists(tu):
    """Every list of declarations/statements in the tree: the file's items and each block's
    statements (the lists the rewrites edit in place)."""
    for node in list(walk(tu)):
        if isinstance(node, TranslationUnit):
            yield node.items
        elif isinstance(node, Compound):
            yield node.stmts


def merge_declarations(tu):
    n = 0
    for lst in statement_lists(tu):
        i = 0
        while i + 1 < len(lst):
            a, b = lst[i], lst[i + 1]
            da = a.decl if isinstance(a, DeclStmt) else a
            db = b.decl if isinstance(b, DeclStmt) else b
            if type(a) is type(b) and _mergeable(da) and _mergeable(db) and \
                    _type_key(da.type) == _type_key(db.type):
                da.decls.extend(db.decls)
                del lst[i + 1]
                n += 1
                continue
            i += 1
    return n


# ------------------------------------------------ prototype parameter names
def drop_prototype_names(tu):
    n = 0
    for it in tu.items:
        if isinstance(it, FuncDef) and it.body is None:
            for p in it.params:
                if p.name and not p.dims:
                    p.name = None
                    n += 1
    return n


def rewrite(tu, keep=(), stats=None):
    from .simplify import fold_constants, inline_constants, inline_single_use
    stats = stats if stats is not None else {}
    stats['dead'] = remove_dead(tu, keep)
    for k in ('constants', 'folded', 'inlined'):
        stats[k] = 0
    for _ in range(8):            # each rewrite can open the way for another; few rounds do
        c = inline_constants(tu, keep)
        f = fold_constants(tu, keep)
        i = inline_single_use(tu, keep)
        d = remove_dead(tu, keep)
        stats['constants'] += c
        stats['folded'] += f
        stats['inlined'] += i
        stats['dead'] += d
        if not (c or f or i or d):
            break
    stats['literals'] = shorten_literals(tu)
    stats['constructors'] = shorten_constructors(tu)
    stats['merged'] = merge_declarations(tu)
    stats['prototypes'] = drop_prototype_names(tu)
    return tu
