"""Scopes, declarations and uses.

Analysis(tu, keep) resolves every identifier of a translation unit to a
Symbol (or records it as external: built-ins, host names, anything not
declared in the file) and says which symbols may be renamed.
"""
from .glsl_names import (BUILTIN_FUNCTIONS, IMPURE_FUNCTIONS, STORAGE,
                         SWIZZLE_RE, is_builtin_type, is_reserved)
from .parser import (Assign, Binary, Block, Call, Case, Compound, Declaration,
                     DeclStmt, DoWhile, ExprStmt, Field, For, FuncDef, Ident,
                     If, Index, InitList, Jump, Layout, Literal, Postfix,
                     QualDecl, StructDef, Switch, Ternary, TypeRef, Unary,
                     While)

INTERFACE = {'in', 'out', 'uniform', 'buffer', 'attribute', 'varying'}


class Symbol:
    def __init__(self, name, kind, func=None, decl=None, quals=()):
        self.name = name
        self.kind = kind          # func var param struct
        self.func = func          # owning FuncDef for locals/params, None for globals
        self.decl = decl          # Declaration / FuncDef list / Param
        self.quals = quals
        self.refs = []            # nodes whose .name is this symbol's name
        self.uses = 0             # references other than declarations
        self.renamable = True
        self.removable = False    # global that may be dropped when unused
        self.pure_init = True

    def __repr__(self):
        return 'Symbol(%s %s uses=%d)' % (self.kind, self.name, self.uses)


class _InstanceRef:
    """Stands for the instance name of an interface block in Symbol.refs."""

    def __init__(self, block):
        self.block = block

    @property
    def name(self):
        return self.block.inst

    @name.setter
    def name(self, v):
        self.block.inst = v


def layout_names(quals):
    names = set()
    for q in quals:
        if isinstance(q, Layout):
            names.update(n for n, _ in q.items)
    return names


def _walk(node):
    from .rewrite import walk
    return walk(node)


class _Collector:
    """Stands for a declaration's symbols while its type is analysed (see declaration)."""


class Analysis:
    def __init__(self, tu, keep=(), rename_bound=False):
        # rename_bound: uniforms with a binding (samplers, images) may be renamed too; for a
        # host that binds them by binding point and never looks their names up
        self.rename_bound = rename_bound
        self.tu = tu
        self.keep = set(keep)
        self.symbols = []
        self.globals = {}         # name -> Symbol
        self.externals = set()    # names used but not declared here
        self.func_globals = {}    # FuncDef -> set of global Symbols used in it
        self.func_locals = {}     # FuncDef -> list of local Symbols
        self.fields = []          # Field nodes
        self.member_decls = []    # Declarators of struct members
        self.kept_members = set()  # member names that must not change
        self.interface_types = set()  # struct names used by interface variables
        self.has_main = False
        # an entry point: main, or a function the caller keeps (--keep), so that code no
        # entry point reaches can go
        self.has_entry = False
        self.scopes = [self.globals]
        self.cur_func = None
        self.owner = None         # the removable declaration being analysed (None: a root)
        self.roots = set()        # symbols used outside every removable declaration
        self.deps = {}            # removable declaration's Symbol -> Symbols it uses
        self._live = None
        self._refs = {}           # id(node) -> Symbol, as far as the walk has come
        self.run()

    # -- scopes ------------------------------------------------------------------
    def declare(self, sym, node):
        if sym.name in self.keep:
            sym.renamable = False
        sym.refs.append(node)
        self._refs[id(node)] = sym
        self.scopes[-1][sym.name] = sym
        self.symbols.append(sym)
        if self.cur_func is not None:
            self.func_locals[self.cur_func].append(sym)
        return sym

    def lookup(self, name):
        for s in reversed(self.scopes):
            if name in s:
                return s[name]
        return None

    def use(self, name, node):
        sym = self.lookup(name)
        if sym is None:
            self.externals.add(name)
            return None
        sym.refs.append(node)
        self._refs[id(node)] = sym
        sym.uses += 1
        if self.owner is None:
            self.roots.add(sym)
        else:
            self.deps.setdefault(self.owner, set()).add(sym)
        if self.cur_func is not None and sym.func is None:
            self.func_globals[self.cur_func].add(sym)
        return sym

    def live(self):
        """Symbols that a root reaches: a use outside every removable declaration is a root,
        a use inside one (a removable local's or global's initializer or type, a removable
        function's body) only keeps something alive if that declaration is alive itself. So a
        chain of unused declarations is dead at once, not one link per pass."""
        if self._live is None:
            seen = set(self.roots)
            work = list(seen)
            while work:
                for d in self.deps.get(work.pop(), ()):
                    if d not in seen:
                        seen.add(d)
                        work.append(d)
            self._live = seen
        return self._live

    # -- walk ---------------------------------------------------------------------
    def run(self):
        # functions are visible everywhere (GLSL needs a prototype before use anyway)
        for it in self.tu.items:
            if isinstance(it, FuncDef):
                sym = self.globals.get(it.name)
                if sym is None:
                    sym = Symbol(it.name, 'func', decl=[])
                    self.globals[it.name] = sym
                    self.symbols.append(sym)
                    sym.renamable = not (it.name == 'main' or it.name in self.keep or
                                         it.name in BUILTIN_FUNCTIONS or
                                         is_reserved(it.name))
                    sym.removable = it.name != 'main' and it.name not in self.keep
                sym.decl.append(it)
                sym.refs.append(it)
                self._refs[id(it)] = sym
                if it.name == 'main' and it.body is not None:
                    self.has_main = True
                if (it.name == 'main' or it.name in self.keep) and it.body is not None:
                    self.has_entry = True
        for it in self.tu.items:
            self.external(it)
        for sd in self.interface_types:
            for m in sd.members:
                for d in m.decls:
                    self.kept_members.add(d.name)
        for d in self.member_decls:
            if SWIZZLE_RE.match(d.name) or d.name == 'length' or d.name in self.keep \
                    or is_reserved(d.name):
                self.kept_members.add(d.name)

    def external(self, it):
        if isinstance(it, Declaration):
            self.declaration(it, is_global=True)
        elif isinstance(it, FuncDef):
            self.function(it)
        elif isinstance(it, Block):
            self.quals(it.quals)
            for m in it.members:
                self.type_spec(m.type, interface=True)
                for d in m.decls:
                    self.kept_members.add(d.name)
                    for x in d.dims:
                        self.expr(x)
            for x in it.inst_dims:
                self.expr(x)
            if it.inst is None:
                for m in it.members:
                    for d in m.decls:
                        s = self.declare(Symbol(d.name, 'var', quals=it.quals), d)
                        s.renamable = False
            else:
                s = self.declare(Symbol(it.inst, 'var', quals=it.quals, decl=it),
                                 _InstanceRef(it))
                s.renamable = it.inst not in self.keep and not is_reserved(it.inst)
        elif isinstance(it, QualDecl):
            self.quals(it.quals)
            for n in it.names:
                self.use(n, Ident(n))
        # Directive / Precision: nothing

    def quals(self, quals):
        for q in quals:
            if isinstance(q, Layout):
                for _, v in q.items:
                    if v is not None:
                        self.expr(v)

    def type_spec(self, ty, interface=False):
        self.quals(ty.quals)
        if isinstance(ty.name, StructDef):
            sd = ty.name
            for m in sd.members:
                self.type_spec(m.type, interface)
                for d in m.decls:
                    self.member_decls.append(d)
                    for x in d.dims:
                        self.expr(x)
            if interface:
                self.interface_types.add(sd)
            if sd.name:
                s = self.declare(Symbol(sd.name, 'struct', decl=sd), sd)
                s.renamable = sd.name not in self.keep and not is_reserved(sd.name)
                s.sd = sd
        elif not is_builtin_type(ty.name):
            s = self.use(ty.name, ty)
            if s is not None and interface and s.kind == 'struct':
                self.interface_types.add(s.sd)
        for x in ty.dims:
            if x is not None:
                self.expr(x)

    def declaration(self, d, is_global=False, in_list=True):
        """in_list: the declaration stands in a statement list, where remove_dead can delete
        it (a for-init or a bare if-branch declaration it cannot)."""
        quals = [q for q in d.type.quals if isinstance(q, str)]
        interface = is_global and bool(INTERFACE & set(quals))
        saved = self.owner
        syms = []
        for dc in d.decls:
            pure = dc.init is None or not self.has_side_effects(dc.init)
            s = Symbol(dc.name, 'var', func=self.cur_func, decl=d, quals=quals)
            s.pure_init = pure
            if is_global:
                lay = layout_names(d.type.quals)
                storage = STORAGE & set(quals)
                if dc.name in self.keep or is_reserved(dc.name):
                    s.renamable = False
                elif storage & INTERFACE:
                    s.renamable = 'location' in lay or (
                        self.rename_bound and 'binding' in lay and storage == {'uniform'})
                s.removable = pure and (not storage or storage == {'shared'} or (
                    storage == {'uniform'} and not (lay & {'location', 'binding'})))
                if dc.name in self.keep or is_reserved(dc.name):
                    s.removable = False
            else:
                s.removable = pure and in_list
            syms.append(s)
        # a declaration that can go takes its type's and initializers' uses with it
        can_go = [s.removable and (self.has_entry or s.func is not None) for s in syms]
        collector = _Collector()
        self.owner = collector if syms and all(can_go) else saved
        self.type_spec(d.type, interface)
        for dc, s, go in zip(d.decls, syms, can_go):
            self.owner = s if go else saved
            for x in dc.dims:
                if x is not None:
                    self.expr(x)
            if dc.init is not None:
                self.expr(dc.init)
            self.declare(s, dc)
            if go:
                self.deps.setdefault(s, set()).update(self.deps.get(collector, ()))
        self.deps.pop(collector, None)
        self.owner = saved

    def function(self, f):
        fsym = self.globals[f.name]
        saved = self.owner
        if self.has_entry and fsym.removable:
            self.owner = fsym
        self.function_body(f)
        self.owner = saved

    def function_body(self, f):
        self.type_spec(f.ret)
        self.cur_func = f
        self.func_globals[f] = set()
        self.func_locals[f] = []
        self.scopes.append({})
        for p in f.params:
            self.type_spec(p.type)
            for x in p.dims:
                if x is not None:
                    self.expr(x)
            if p.name:
                s = Symbol(p.name, 'param', func=f, decl=p)
                self.declare(s, p)
        if f.body is not None:
            for st in f.body.stmts:
                self.stmt(st, True)
        self.scopes.pop()
        self.cur_func = None

    def sub(self, st):
        self.scopes.append({})
        self.stmt(st)
        self.scopes.pop()

    def stmt(self, st, in_list=False):
        if isinstance(st, Compound):
            self.scopes.append({})
            for x in st.stmts:
                self.stmt(x, True)
            self.scopes.pop()
        elif isinstance(st, DeclStmt):
            self.declaration(st.decl, in_list=in_list)
        elif isinstance(st, ExprStmt):
            if st.expr is not None:
                self.expr(st.expr)
        elif isinstance(st, If):
            self.expr(st.cond)
            self.sub(st.then)
            if st.els is not None:
                self.sub(st.els)
        elif isinstance(st, For):
            self.scopes.append({})
            self.stmt(st.init)
            if st.cond is not None:
                self.expr(st.cond)
            if st.step is not None:
                self.expr(st.step)
            self.sub(st.body)
            self.scopes.pop()
        elif isinstance(st, While):
            self.expr(st.cond)
            self.sub(st.body)
        elif isinstance(st, DoWhile):
            self.sub(st.body)
            self.expr(st.cond)
        elif isinstance(st, Switch):
            self.expr(st.expr)
            self.stmt(st.body)
        elif isinstance(st, Case):
            if st.expr is not None:
                self.expr(st.expr)
        elif isinstance(st, Jump):
            if st.expr is not None:
                self.expr(st.expr)

    def expr(self, e):
        if e is None:
            return
        if isinstance(e, Ident):
            self.use(e.name, e)
        elif isinstance(e, Literal):
            pass
        elif isinstance(e, (Binary, Assign)):
            self.expr(e.l)
            self.expr(e.r)
        elif isinstance(e, Ternary):
            self.expr(e.c)
            self.expr(e.a)
            self.expr(e.b)
        elif isinstance(e, (Unary, Postfix)):
            self.expr(e.e)
        elif isinstance(e, Index):
            self.expr(e.e)
            self.expr(e.i)
        elif isinstance(e, Field):
            self.expr(e.e)
            self.fields.append(e)
        elif isinstance(e, Call):
            if isinstance(e.fn, TypeRef):
                if not is_builtin_type(e.fn.name):
                    self.use(e.fn.name, e.fn)
                for x in e.fn.dims:
                    if x is not None:
                        self.expr(x)
            else:
                self.expr(e.fn)
            for a in e.args:
                self.expr(a)
        elif isinstance(e, InitList):
            for a in e.items:
                self.expr(a)
        else:
            raise TypeError('cannot analyse %r' % (e,))

    # -- purity --------------------------------------------------------------------
    def _ref_map(self):
        return self._refs

    def pure_function(self, sym):
        """A user function whose call has no effect beyond its value: every overload has a
        body, no out/inout parameter, writes no global or built-in variable, has no discard
        and calls only pure functions (GLSL has no recursion, so this terminates)."""
        cache = self.__dict__.setdefault('_pure', {})
        if sym in cache:
            return cache[sym]
        cache[sym] = False            # while deciding (a cycle would be an error anyway)
        refs = self._ref_map()
        ok = True
        for f in sym.decl:
            if f.body is None and len(sym.decl) > 1:
                continue              # a prototype of a defined overload
            if f.body is None or any(set(p.type.quals) & {'out', 'inout'} for p in f.params):
                ok = False
                break
            for n in _walk(f.body):
                targets = []
                if isinstance(n, Assign):
                    targets.append(n.l)
                elif isinstance(n, (Unary, Postfix)) and n.op in ('++', '--'):
                    targets.append(n.e)
                elif isinstance(n, Jump) and n.kind == 'discard':
                    ok = False
                elif isinstance(n, Call) and isinstance(n.fn, Ident):
                    callee = refs.get(id(n.fn))
                    if callee is not None and callee.kind == 'func':
                        ok = ok and self.pure_function(callee)
                    elif n.fn.name in IMPURE_FUNCTIONS or n.fn.name not in BUILTIN_FUNCTIONS:
                        ok = False
                    elif n.fn.name in ('modf', 'frexp', 'uaddCarry', 'usubBorrow',
                                       'umulExtended', 'imulExtended'):
                        targets.extend(n.args)
                for t in targets:
                    while isinstance(t, (Field, Index)):
                        t = t.e
                    ts = refs.get(id(t)) if isinstance(t, Ident) else None
                    if ts is None or ts.func is None:
                        ok = False        # a global, a built-in output or something unknown
                if not ok:
                    break
            if not ok:
                break
        cache[sym] = ok
        return ok

    def function_reads(self, sym):
        """Names of the global variables a user function reads, also through its callees."""
        out, seen, work = set(), {sym}, [sym]
        while work:
            f = work.pop()
            for fd in f.decl:
                for g in self.func_globals.get(fd, ()):
                    if g.kind == 'func':
                        if g not in seen:
                            seen.add(g)
                            work.append(g)
                    else:
                        out.add(g.name)
        return out

    def has_side_effects(self, e):
        if isinstance(e, (Assign,)):
            return True
        if isinstance(e, (Unary, Postfix)):
            return e.op in ('++', '--') or self.has_side_effects(e.e)
        if isinstance(e, Binary):
            return self.has_side_effects(e.l) or self.has_side_effects(e.r)
        if isinstance(e, Ternary):
            return any(self.has_side_effects(x) for x in (e.c, e.a, e.b))
        if isinstance(e, Index):
            return self.has_side_effects(e.e) or self.has_side_effects(e.i)
        if isinstance(e, Field):
            return self.has_side_effects(e.e)
        if isinstance(e, InitList):
            return any(self.has_side_effects(x) for x in e.items)
        if isinstance(e, Call):
            if isinstance(e.fn, TypeRef):
                pass
            elif isinstance(e.fn, Ident):
                n = e.fn.name
                sym = self.lookup(n)
                if sym is not None and sym.kind == 'func':
                    if not self.pure_function(sym):
                        return True     # it may write out/inout arguments or globals
                elif sym is not None or n not in BUILTIN_FUNCTIONS or n in IMPURE_FUNCTIONS:
                    return True
            else:
                if self.has_side_effects(e.fn):
                    return True
            return any(self.has_side_effects(a) for a in e.args)
        return False
