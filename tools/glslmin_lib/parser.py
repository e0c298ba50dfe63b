"""Recursive-descent parser for GLSL 4.60 (after preprocessing) into an AST."""
from . import error_at
from .glsl_names import QUALIFIERS, is_builtin_type


# ---------------------------------------------------------------- AST nodes
class Node:
    _fields = ()

    def __init__(self, *args, tok=None):
        for f, a in zip(self._fields, args):
            setattr(self, f, a)
        self.tok = tok

    def __repr__(self):
        return '%s(%s)' % (type(self).__name__, ', '.join(
            '%s=%r' % (f, getattr(self, f)) for f in self._fields))


class TranslationUnit(Node):
    _fields = ('items',)


class Directive(Node):
    _fields = ('text',)


class Layout(Node):
    _fields = ('items',)     # list of (name, expr-or-None)


class TypeSpec(Node):
    # quals: list of str / Layout; name: str (type name) or StructDef; dims: list of expr/None
    _fields = ('quals', 'name', 'dims')


class StructDef(Node):
    _fields = ('name', 'members')   # members: list of Declaration


class Declarator(Node):
    _fields = ('name', 'dims', 'init')


class Declaration(Node):
    _fields = ('type', 'decls')


class QualDecl(Node):       # "layout(local_size_x=8) in;"  "invariant gl_Position;"
    _fields = ('quals', 'names')


class Block(Node):          # interface block
    _fields = ('quals', 'name', 'members', 'inst', 'inst_dims')


class Precision(Node):
    _fields = ('prec', 'type')


class Param(Node):
    _fields = ('type', 'name', 'dims')


class FuncDef(Node):
    _fields = ('ret', 'name', 'params', 'body')   # body None: prototype


class Compound(Node):
    _fields = ('stmts',)


class DeclStmt(Node):
    _fields = ('decl',)


class ExprStmt(Node):
    _fields = ('expr',)     # None: empty statement


class If(Node):
    _fields = ('cond', 'then', 'els')


class For(Node):
    _fields = ('init', 'cond', 'step', 'body')


class While(Node):
    _fields = ('cond', 'body')


class DoWhile(Node):
    _fields = ('body', 'cond')


class Switch(Node):
    _fields = ('expr', 'body')


class Case(Node):
    _fields = ('expr',)     # None: default


class Jump(Node):
    _fields = ('kind', 'expr')   # break continue return discard


class Ident(Node):
    _fields = ('name',)


class Literal(Node):
    _fields = ('text',)


class TypeRef(Node):        # constructor callee: vec3, S, float[3]
    _fields = ('name', 'dims')


class Unary(Node):
    _fields = ('op', 'e')


class Postfix(Node):
    _fields = ('op', 'e')


class Binary(Node):
    _fields = ('op', 'l', 'r')


class Assign(Node):
    _fields = ('op', 'l', 'r')


class Ternary(Node):
    _fields = ('c', 'a', 'b')


class Call(Node):
    _fields = ('fn', 'args')


class Index(Node):
    _fields = ('e', 'i')


class Field(Node):
    _fields = ('e', 'name')


class InitList(Node):
    _fields = ('items',)


ASSIGN_OPS = {'=', '+=', '-=', '*=', '/=', '%=', '<<=', '>>=', '&=', '^=', '|='}
BINARY_PREC = {
    '||': 4, '^^': 5, '&&': 6, '|': 7, '^': 8, '&': 9, '==': 10, '!=': 10,
    '<': 11, '>': 11, '<=': 11, '>=': 11, '<<': 12, '>>': 12, '+': 13, '-': 13,
    '*': 14, '/': 14, '%': 14,
}


class Parser:
    def __init__(self, toks):
        self.toks = toks
        self.i = 0
        self.types = set()      # struct names declared so far

    # -- helpers ---------------------------------------------------------------
    @property
    def tok(self):
        return self.toks[self.i]

    def peek(self, k=0):
        j = min(self.i + k, len(self.toks) - 1)
        return self.toks[j]

    def next(self):
        t = self.toks[self.i]
        if t.kind != 'eof':
            self.i += 1
        return t

    def at(self, text):
        t = self.toks[self.i]
        return t.text == text and t.kind in ('op', 'id')

    def accept(self, text):
        if self.at(text):
            return self.next()
        return None

    def expect(self, text):
        if not self.at(text):
            self.fail("expected '%s'" % text)
        return self.next()

    def fail(self, msg):
        t = self.tok
        got = 'end of file' if t.kind == 'eof' else "'%s'" % t.text
        if t.kind == 'dir':
            got = 'preprocessor line'
        raise error_at(t, '%s, got %s' % (msg, got))

    def ident(self, what='identifier'):
        t = self.tok
        if t.kind != 'id' or t.text in QUALIFIERS or self.is_type(t.text):
            self.fail('expected %s' % what)
        return self.next()

    def is_type(self, name):
        return name in self.types or is_builtin_type(name) or name == 'struct'

    def is_qual(self, t):
        return t.kind == 'id' and (t.text in QUALIFIERS or t.text == 'layout')

    # -- top level ---------------------------------------------------------------
    def parse(self):
        items = []
        while self.tok.kind != 'eof':
            if self.tok.kind == 'dir':
                t = self.next()
                items.append(Directive(t.text, tok=t))
            elif self.accept(';'):
                pass
            else:
                items.append(self.external())
        return TranslationUnit(items)

    def external(self):
        start = self.tok
        if self.at('precision'):
            return self.precision()
        quals = self.qualifiers()
        t = self.tok
        if quals and self.at(';'):
            self.next()
            return QualDecl(quals, [], tok=start)
        if quals and t.kind == 'id' and not self.is_type(t.text):
            nt = self.peek(1).text
            if nt == '{':
                return self.block(quals, start)
            if nt in (';', ','):
                names = [self.next().text]
                while self.accept(','):
                    names.append(self.ident().text)
                self.expect(';')
                return QualDecl(quals, names, tok=start)
        ty = self.type_spec(quals)
        if self.accept(';'):
            return Declaration(ty, [], tok=start)
        name = self.ident()
        if self.at('('):
            return self.function(ty, name, start)
        return self.declarator_list(ty, name, start)

    def precision(self):
        start = self.next()
        p = self.next()
        if p.text not in ('highp', 'mediump', 'lowp'):
            raise error_at(p, 'expected precision qualifier')
        t = self.next()
        if not is_builtin_type(t.text):
            raise error_at(t, 'expected type in precision statement')
        self.expect(';')
        return Precision(p.text, t.text, tok=start)

    def qualifiers(self):
        quals = []
        while self.is_qual(self.tok):
            t = self.next()
            if t.text == 'layout':
                self.expect('(')
                items = []
                while True:
                    n = self.tok
                    if n.kind != 'id':
                        self.fail('expected layout qualifier name')
                    self.next()
                    val = None
                    if self.accept('='):
                        val = self.assignment()
                    items.append((n.text, val))
                    if not self.accept(','):
                        break
                self.expect(')')
                quals.append(Layout(items, tok=t))
            elif t.text == 'subroutine' and self.at('('):
                self.fail('subroutine type lists are not supported')
            else:
                quals.append(t.text)
        return quals

    def block(self, quals, start):
        name = self.next().text
        self.expect('{')
        members = []
        while not self.accept('}'):
            mstart = self.tok
            mq = self.qualifiers()
            ty = self.type_spec(mq)
            decls = [self.declarator(self.ident('member name'))]
            while self.accept(','):
                decls.append(self.declarator(self.ident('member name')))
            self.expect(';')
            members.append(Declaration(ty, decls, tok=mstart))
        inst = None
        dims = []
        if self.tok.kind == 'id' and not self.at(';'):
            inst = self.ident('instance name').text
            dims = self.array_dims()
        self.expect(';')
        return Block(quals, name, members, inst, dims, tok=start)

    def array_dims(self):
        dims = []
        while self.at('['):
            self.next()
            if self.accept(']'):
                dims.append(None)
            else:
                dims.append(self.expression())
                self.expect(']')
        return dims

    def type_spec(self, quals):
        t = self.tok
        if self.at('struct'):
            self.next()
            name = None
            if self.tok.kind == 'id' and not self.at('{'):
                name = self.next().text
                self.types.add(name)
            self.expect('{')
            members = []
            while not self.accept('}'):
                mstart = self.tok
                mq = self.qualifiers()
                ty = self.type_spec(mq)
                decls = [self.declarator(self.ident('member name'))]
                while self.accept(','):
                    decls.append(self.declarator(self.ident('member name')))
                self.expect(';')
                members.append(Declaration(ty, decls, tok=mstart))
            sd = StructDef(name, members, tok=t)
            return TypeSpec(quals, sd, self.array_dims(), tok=t)
        if t.kind != 'id' or not self.is_type(t.text):
            self.fail('expected type')
        self.next()
        return TypeSpec(quals, t.text, self.array_dims(), tok=t)

    def declarator(self, name_tok, with_init=False):
        dims = self.array_dims()
        init = None
        if with_init and self.accept('='):
            init = self.initializer()
        return Declarator(name_tok.text, dims, init, tok=name_tok)

    def initializer(self):
        if self.at('{'):
            t = self.next()
            items = [self.initializer()]
            while self.accept(','):
                if self.at('}'):
                    break
                items.append(self.initializer())
            self.expect('}')
            return InitList(items, tok=t)
        return self.assignment()

    def declarator_list(self, ty, name_tok, start):
        decls = [self.declarator(name_tok, True)]
        while self.accept(','):
            decls.append(self.declarator(self.ident(), True))
        self.expect(';')
        return Declaration(ty, decls, tok=start)

    def function(self, ret, name_tok, start):
        self.expect('(')
        params = []
        if self.at('void') and self.peek(1).text == ')':
            self.next()
        while not self.at(')'):
            pstart = self.tok
            pq = self.qualifiers()
            pty = self.type_spec(pq)
            pname = None
            pdims = []
            if self.tok.kind == 'id' and not self.is_type(self.tok.text):
                pname = self.next().text
                pdims = self.array_dims()
            params.append(Param(pty, pname, pdims, tok=pstart))
            if not self.accept(','):
                break
        self.expect(')')
        body = None
        if not self.accept(';'):
            if not self.at('{'):
                self.fail("expected '{' or ';'")
            body = self.compound()
        return FuncDef(ret, name_tok.text, params, body, tok=name_tok)

    # -- statements ----------------------------------------------------------------
    def compound(self):
        t = self.expect('{')
        stmts = []
        while not self.accept('}'):
            if self.tok.kind == 'eof':
                self.fail("expected '}'")
            stmts.append(self.statement())
        return Compound(stmts, tok=t)

    def starts_declaration(self):
        t = self.tok
        if t.kind == 'dir':
            raise error_at(t, 'preprocessor line inside a function is not supported')
        if self.is_qual(t) or t.text == 'struct':
            return True
        if t.kind == 'id' and self.is_type(t.text):
            save = self.i
            try:
                self.next()
                self.array_dims()
                return self.tok.kind == 'id' and not self.is_type(self.tok.text)
            except Exception:
                return False
            finally:
                self.i = save
        return False

    def statement(self):
        t = self.tok
        k = t.text if t.kind == 'id' or t.kind == 'op' else None
        if k == '{':
            return self.compound()
        if k == ';':
            self.next()
            return ExprStmt(None, tok=t)
        if k == 'if':
            self.next()
            self.expect('(')
            c = self.expression()
            self.expect(')')
            th = self.statement()
            el = self.statement() if self.accept('else') else None
            return If(c, th, el, tok=t)
        if k == 'for':
            self.next()
            self.expect('(')
            if self.accept(';'):
                init = ExprStmt(None, tok=t)
            else:
                init = self.simple_statement()
            cond = None if self.at(';') else self.condition()
            self.expect(';')
            step = None if self.at(')') else self.expression()
            self.expect(')')
            return For(init, cond, step, self.statement(), tok=t)
        if k == 'while':
            self.next()
            self.expect('(')
            c = self.condition()
            self.expect(')')
            return While(c, self.statement(), tok=t)
        if k == 'do':
            self.next()
            body = self.statement()
            self.expect('while')
            self.expect('(')
            c = self.expression()
            self.expect(')')
            self.expect(';')
            return DoWhile(body, c, tok=t)
        if k == 'switch':
            self.next()
            self.expect('(')
            e = self.expression()
            self.expect(')')
            return Switch(e, self.compound(), tok=t)
        if k == 'case':
            self.next()
            e = self.expression()
            self.expect(':')
            return Case(e, tok=t)
        if k == 'default':
            self.next()
            self.expect(':')
            return Case(None, tok=t)
        if k in ('break', 'continue', 'discard'):
            self.next()
            self.expect(';')
            return Jump(k, None, tok=t)
        if k == 'return':
            self.next()
            e = None if self.at(';') else self.expression()
            self.expect(';')
            return Jump('return', e, tok=t)
        return self.simple_statement()

    def condition(self):
        if self.starts_declaration():
            self.fail('declarations as loop conditions are not supported')
        return self.expression()

    def simple_statement(self):
        t = self.tok
        if self.starts_declaration():
            quals = self.qualifiers()
            ty = self.type_spec(quals)
            if self.accept(';'):
                return DeclStmt(Declaration(ty, [], tok=t), tok=t)
            name = self.ident()
            return DeclStmt(self.declarator_list(ty, name, t), tok=t)
        e = self.expression()
        self.expect(';')
        return ExprStmt(e, tok=t)

    # -- expressions ---------------------------------------------------------------
    def expression(self):
        e = self.assignment()
        while self.at(','):
            t = self.next()
            e = Binary(',', e, self.assignment(), tok=t)
        return e

    def assignment(self):
        lhs = self.ternary()
        t = self.tok
        if t.kind == 'op' and t.text in ASSIGN_OPS:
            self.next()
            return Assign(t.text, lhs, self.assignment(), tok=t)
        return lhs

    def ternary(self):
        c = self.binary(4)
        if self.at('?'):
            t = self.next()
            a = self.expression()
            self.expect(':')
            b = self.assignment()
            return Ternary(c, a, b, tok=t)
        return c

    def binary(self, prec):
        if prec > 14:
            return self.unary()
        e = self.binary(prec + 1)
        while True:
            t = self.tok
            if t.kind == 'op' and BINARY_PREC.get(t.text) == prec:
                self.next()
                e = Binary(t.text, e, self.binary(prec + 1), tok=t)
            else:
                return e

    def unary(self):
        t = self.tok
        if t.kind == 'op' and t.text in ('++', '--', '+', '-', '!', '~'):
            self.next()
            return Unary(t.text, self.unary(), tok=t)
        return self.postfix(self.primary())

    def postfix(self, e):
        while True:
            t = self.tok
            if self.at('['):
                self.next()
                i = self.expression()
                self.expect(']')
                e = Index(e, i, tok=t)
            elif self.at('.'):
                self.next()
                n = self.tok
                if n.kind != 'id':
                    self.fail('expected field name')
                self.next()
                e = Field(e, n.text, tok=n)
            elif self.at('('):
                if not isinstance(e, (Ident, Field)):
                    self.fail("unexpected '('")
                e = Call(e, self.arguments(), tok=t)
            elif self.at('++') or self.at('--'):
                self.next()
                e = Postfix(t.text, e, tok=t)
            else:
                return e

    def arguments(self):
        self.expect('(')
        args = []
        if self.at('void') and self.peek(1).text == ')':
            self.next()
        if not self.at(')'):
            args.append(self.assignment())
            while self.accept(','):
                args.append(self.assignment())
        self.expect(')')
        return args

    def primary(self):
        t = self.tok
        if t.kind == 'num':
            self.next()
            return Literal(t.text, tok=t)
        if t.kind == 'id':
            if t.text in ('true', 'false'):
                self.next()
                return Literal(t.text, tok=t)
            if self.is_type(t.text) and t.text != 'struct':
                self.next()
                dims = self.array_dims()
                if not self.at('('):
                    self.fail("expected '(' after type name")
                return Call(TypeRef(t.text, dims, tok=t), self.arguments(), tok=t)
            if t.text in QUALIFIERS or t.text == 'layout' or t.text in (
                    'if', 'else', 'for', 'while', 'do', 'switch', 'case', 'default',
                    'return', 'break', 'continue', 'discard', 'struct', 'precision'):
                self.fail('expected expression')
            self.next()
            return Ident(t.text, tok=t)
        if self.at('('):
            self.next()
            e = self.expression()
            self.expect(')')
            return e
        self.fail('expected expression')


def parse(toks):
    return Parser(toks).parse()
