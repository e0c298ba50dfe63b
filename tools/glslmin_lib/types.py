"""A small, conservative type inference for expressions, for the rewrites that must not change
a type (inlining a local whose declaration converted its initializer implicitly, `float x = 1;`,
would turn `x / 2` into integer division). type_of() answers a type name ('float', 'vec3',
'ivec2', 'mat4', a struct name...) or None when it is not sure; callers treat None as "do not
rewrite"."""
import re

from .glsl_names import BUILTIN_TYPES
from .parser import (Assign, Binary, Call, Field, Ident, Index, Literal, Postfix, Ternary,
                     TypeRef, Unary)
from .analyse import SWIZZLE_RE

_KIND = {'': 'float', 'i': 'int', 'u': 'uint', 'b': 'bool', 'd': 'double'}
_VEC = re.compile(r'^([iubd]?)vec([234])$')
_MAT = re.compile(r'^(d?)mat([234])(?:x([234]))?$')

BUILTIN_VARS = {
    'gl_FragCoord': 'vec4', 'gl_Position': 'vec4', 'gl_PointCoord': 'vec2',
    'gl_FragDepth': 'float', 'gl_FrontFacing': 'bool', 'gl_VertexID': 'int',
    'gl_InstanceID': 'int', 'gl_VertexIndex': 'int', 'gl_InstanceIndex': 'int',
    'gl_PrimitiveID': 'int', 'gl_Layer': 'int', 'gl_SampleID': 'int',
    'gl_GlobalInvocationID': 'uvec3', 'gl_LocalInvocationID': 'uvec3',
    'gl_WorkGroupID': 'uvec3', 'gl_NumWorkGroups': 'uvec3', 'gl_WorkGroupSize': 'uvec3',
    'gl_LocalInvocationIndex': 'uint', 'gl_InvocationID': 'int', 'gl_PointSize': 'float',
}

# result = type of the first argument
_SAME_AS_FIRST = set('''
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod min max clamp mix
normalize faceforward reflect refract fma dFdx dFdy dFdxFine dFdyFine dFdxCoarse dFdyCoarse
fwidth fwidthFine fwidthCoarse inverse matrixCompMult bitfieldReverse bitfieldExtract
bitfieldInsert cross not
'''.split())
_SAME_AS_LAST = {'step', 'smoothstep'}
_SCALAR_OF_FIRST = {'length', 'distance', 'dot', 'determinant'}
_BVEC_OF_FIRST = {'lessThan', 'lessThanEqual', 'greaterThan', 'greaterThanEqual', 'equal',
                  'notEqual'}
_TEXTURE = set('''
texture textureLod textureOffset textureLodOffset textureGrad textureGradOffset textureProj
textureProjLod textureProjOffset textureProjLodOffset textureProjGrad textureProjGradOffset
texelFetch texelFetchOffset
'''.split())


def kind(t):
    """Scalar kind of a scalar, vector or matrix type name, or None."""
    if t in _KIND.values():
        return t
    m = _VEC.match(t or '')
    if m:
        return _KIND[m.group(1)]
    m = _MAT.match(t or '')
    if m:
        return 'double' if m.group(1) else 'float'
    return None


def size(t):
    """Components of a scalar (1) or vector type; None for anything else."""
    if t in _KIND.values():
        return 1
    m = _VEC.match(t or '')
    return int(m.group(2)) if m else None


def vec_of(k, n):
    if n == 1:
        return k
    prefix = {v: p for p, v in _KIND.items()}[k]
    return '%svec%d' % (prefix, n)


def mat_shape(t):
    """(columns, rows) of a matrix type name, or None."""
    m = _MAT.match(t or '')
    if not m:
        return None
    c = int(m.group(2))
    return c, int(m.group(3) or c)


def mat_of(k, cols, rows):
    return '%smat%d%s' % ('d' if k == 'double' else '', cols,
                          '' if cols == rows else 'x%d' % rows)


def literal_type(text):
    if text in ('true', 'false'):
        return 'bool'
    t = text.lower()
    if t.startswith('0x'):
        return 'uint' if t.endswith('u') else 'int'
    if '.' in t or 'e' in t:
        return 'double' if t.endswith('lf') else 'float'
    return 'uint' if t.endswith('u') else 'int'


class Types:
    """type_of(e) for expressions of one translation unit. `symbol_of(ident_node)` gives the
    declaration a name resolves to (from an Analysis)."""

    def __init__(self, analysis):
        self.sym = {}
        for s in analysis.symbols:
            for r in s.refs:
                self.sym[id(r)] = s
        self.structs = {}
        for s in analysis.symbols:
            if s.kind == 'struct':
                self.structs[s.name] = {d.name: (m.type, d.dims)
                                        for m in s.sd.members for d in m.decls}

    # -- declared types ------------------------------------------------------------
    def declared(self, s):
        """(type name, is array) of a variable/parameter symbol, or None."""
        from .parser import Block, Declaration, Param
        d = s.decl
        if isinstance(d, Param):
            if isinstance(d.type.name, str):
                return d.type.name, bool(d.dims or d.type.dims)
            return None
        if isinstance(d, Declaration):
            if not isinstance(d.type.name, str):
                return (d.type.name.name, True) if d.type.name.name else None
            for dc in d.decls:
                if dc.name == s.name or (s.refs and dc is s.refs[0]):
                    return d.type.name, bool(dc.dims or d.type.dims)
            return d.type.name, bool(d.type.dims)
        if isinstance(d, Block):
            return None
        return None

    # -- expressions -----------------------------------------------------------------
    def type_of(self, e):
        t = self._type(e)
        return t if isinstance(t, str) else None

    def _type(self, e):
        if isinstance(e, Literal):
            return literal_type(e.text)
        if isinstance(e, Ident):
            s = self.sym.get(id(e))
            if s is None:
                return BUILTIN_VARS.get(e.name)
            if s.kind not in ('var', 'param'):
                return None
            d = self.declared(s)
            if d is None:
                return None
            return ('array', d[0]) if d[1] else d[0]
        if isinstance(e, Unary):
            t = self._type(e.e)
            if e.op == '!':
                return 'bool' if t == 'bool' else None
            return t if isinstance(t, str) else None
        if isinstance(e, Postfix):
            return self.type_of(e.e)
        if isinstance(e, Binary):
            return self.binary(e.op, self._type(e.l), self._type(e.r))
        if isinstance(e, Ternary):
            a, b = self.type_of(e.a), self.type_of(e.b)
            return a if a == b else None
        if isinstance(e, Field):
            t = self.type_of(e.e)
            k = kind(t)
            if k and size(t) and SWIZZLE_RE.match(e.name):
                return vec_of(k, len(e.name))
            if t in self.structs and e.name in self.structs[t]:
                ty, dims = self.structs[t][e.name]
                if isinstance(ty.name, str):
                    return ('array', ty.name) if (dims or ty.dims) else ty.name
            return None
        if isinstance(e, Index):
            t = self._type(e.e)
            if isinstance(t, tuple):
                return t[1]
            if size(t) and size(t) > 1:
                return kind(t)
            shape = mat_shape(t)
            if shape:
                return vec_of(kind(t), shape[1])
            return None
        if isinstance(e, Call):
            return self.call(e)
        if isinstance(e, Assign):
            return None
        return None

    def binary(self, op, a, b):
        if isinstance(a, tuple) or isinstance(b, tuple) or a is None or b is None:
            return None
        if op in ('<', '>', '<=', '>=', '==', '!=', '&&', '||', '^^'):
            return 'bool'
        if op == ',':
            return b
        if op in ('<<', '>>'):
            return a if kind(a) in ('int', 'uint') else None
        ka, kb = kind(a), kind(b)
        if ka is None or ka != kb or ka == 'bool':
            return None
        if a == b:
            return a
        ma, mb = mat_shape(a), mat_shape(b)
        if op == '*' and (ma or mb):
            if ma and mb:
                return mat_of(ka, mb[0], ma[1]) if ma[0] == mb[1] else None
            if ma and size(b) == ma[0]:
                return vec_of(ka, ma[1])
            if mb and size(a) == mb[1]:
                return vec_of(ka, mb[0])
            if ma and size(b) == 1:
                return a
            if mb and size(a) == 1:
                return b
            return None
        if op in ('+', '-', '*', '/', '%', '&', '|', '^'):
            if size(a) == 1 and (size(b) or mb):
                return b
            if size(b) == 1 and (size(a) or ma):
                return a
        return None

    def call(self, e):
        if isinstance(e.fn, TypeRef):
            if e.fn.dims:
                return None
            return e.fn.name if e.fn.name in BUILTIN_TYPES or e.fn.name in self.structs \
                else None
        if not isinstance(e.fn, Ident):
            return None
        name = e.fn.name
        s = self.sym.get(id(e.fn))
        if s is not None:
            if s.kind != 'func':
                return None
            rets = {f.ret.name for f in s.decl if isinstance(f.ret.name, str) and
                    not f.ret.dims}
            return rets.pop() if len(rets) == 1 and len(s.decl) == len(
                [f for f in s.decl if isinstance(f.ret.name, str)]) else None
        args = [self.type_of(a) for a in e.args]
        if not args:
            return None
        if name in _SAME_AS_FIRST:
            return args[0]
        if name in _SAME_AS_LAST:
            return args[-1]
        if name in _SCALAR_OF_FIRST:
            return kind(args[0]) if kind(args[0]) in ('float', 'double') else None
        if name in _BVEC_OF_FIRST:
            return vec_of('bool', size(args[0])) if size(args[0]) else None
        if name in ('any', 'all'):
            return 'bool'
        if name == 'transpose':
            shape = mat_shape(args[0])
            return mat_of(kind(args[0]), shape[1], shape[0]) if shape else None
        if name in _TEXTURE or name in ('textureGather', 'imageLoad'):
            st = args[0] or ''
            if not re.match(r'^[iu]?(sampler|image)', st):
                return None
            if 'Shadow' in st and name != 'textureGather':
                return 'float'
            if st.startswith(('isampler', 'iimage')):
                return 'ivec4'
            if st.startswith(('usampler', 'uimage')):
                return 'uvec4'
            return 'vec4'
        n = size(args[0])
        if name == 'floatBitsToInt' and n:
            return vec_of('int', n)
        if name == 'floatBitsToUint' and n:
            return vec_of('uint', n)
        if name in ('intBitsToFloat', 'uintBitsToFloat') and n:
            return vec_of('float', n)
        return None
