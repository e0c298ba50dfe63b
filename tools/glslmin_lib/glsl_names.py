"""GLSL 4.60 keywords, built-in types, functions and variables."""
import re

KEYWORDS = set('''
attribute const uniform varying buffer shared coherent volatile restrict
readonly writeonly atomic_uint layout centroid flat smooth noperspective patch
sample break continue do for while switch case default if else subroutine in
out inout true false invariant precise discard return struct lowp mediump highp
precision
common partition active asm class union enum typedef template this resource
goto inline noinline public static extern external interface long short half
fixed unsigned superp input output filter sizeof cast namespace using
sampler3DRect demote
'''.split())

QUALIFIERS = set('''
const in out inout uniform buffer shared attribute varying centroid sample
patch flat smooth noperspective invariant precise highp mediump lowp coherent
volatile restrict readonly writeonly subroutine
'''.split())

STORAGE = {'in', 'out', 'uniform', 'buffer', 'shared', 'attribute', 'varying', 'inout'}

_BASIC = ['void', 'bool', 'int', 'uint', 'float', 'double']
_VECS = [p + 'vec' + n for p in ('', 'd', 'i', 'u', 'b') for n in '234']
_MATS = [p + 'mat' + a for p in ('', 'd') for a in ('2', '3', '4')] + \
        [p + 'mat%sx%s' % (a, b) for p in ('', 'd') for a in '234' for b in '234']
_OPAQUE_RE = re.compile(
    r'^[iu]?(sampler|image|texture)(1D|2D|3D|Cube|2DRect|Buffer)(MS)?(Array)?(Shadow)?$')
_OPAQUE_MISC = {'sampler', 'samplerShadow', 'atomic_uint', 'subpassInput',
                'subpassInputMS', 'isubpassInput', 'usubpassInput'}

BUILTIN_TYPES = set(_BASIC + _VECS + _MATS)
# reserved vector/matrix spellings (hvec, fvec...)
RESERVED_TYPES = set(p + 'vec' + n for p in ('h', 'f') for n in '234')

FLOAT_CTORS = set(['vec2', 'vec3', 'vec4', 'dvec2', 'dvec3', 'dvec4'] + _MATS)
VEC_CTORS = {v: int(v[-1]) for v in _VECS}


def is_builtin_type(name):
    return name in BUILTIN_TYPES or name in _OPAQUE_MISC or bool(_OPAQUE_RE.match(name))


BUILTIN_FUNCTIONS = set('''
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh
pow exp log exp2 log2 sqrt inversesqrt abs sign floor trunc round roundEven
ceil fract mod modf min max clamp mix step smoothstep isnan isinf
floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat fma frexp ldexp
packUnorm2x16 packSnorm2x16 packUnorm4x8 packSnorm4x8 unpackUnorm2x16
unpackSnorm2x16 unpackUnorm4x8 unpackSnorm4x8 packHalf2x16 unpackHalf2x16
packDouble2x32 unpackDouble2x32 length distance dot cross normalize ftransform
faceforward reflect refract matrixCompMult outerProduct transpose determinant
inverse lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any
all not uaddCarry usubBorrow umulExtended imulExtended bitfieldExtract
bitfieldInsert bitfieldReverse bitCount findLSB findMSB textureSize
textureQueryLod textureQueryLevels textureSamples texture textureProj
textureLod textureOffset texelFetch texelFetchOffset textureProjOffset
textureLodOffset textureProjLod textureProjLodOffset textureGrad
textureGradOffset textureProjGrad textureProjGradOffset textureGather
textureGatherOffset textureGatherOffsets texture1D texture1DProj
texture1DLod texture1DProjLod texture2D texture2DProj texture2DLod
texture2DProjLod texture3D texture3DProj texture3DLod texture3DProjLod
textureCube textureCubeLod shadow1D shadow2D shadow1DProj shadow2DProj
shadow1DLod shadow2DLod shadow1DProjLod shadow2DProjLod atomicCounterIncrement
atomicCounterDecrement atomicCounter atomicCounterAdd atomicCounterSubtract
atomicCounterMin atomicCounterMax atomicCounterAnd atomicCounterOr
atomicCounterXor atomicCounterExchange atomicCounterCompSwap atomicAdd
atomicMin atomicMax atomicAnd atomicOr atomicXor atomicExchange atomicCompSwap
imageSize imageSamples imageLoad imageStore imageAtomicAdd imageAtomicMin
imageAtomicMax imageAtomicAnd imageAtomicOr imageAtomicXor imageAtomicExchange
imageAtomicCompSwap dFdx dFdy dFdxFine dFdyFine dFdxCoarse dFdyCoarse fwidth
fwidthFine fwidthCoarse interpolateAtCentroid interpolateAtSample
interpolateAtOffset noise1 noise2 noise3 noise4 EmitStreamVertex
EndStreamPrimitive EmitVertex EndPrimitive barrier memoryBarrier
memoryBarrierAtomicCounter memoryBarrierBuffer memoryBarrierShared
memoryBarrierImage groupMemoryBarrier anyInvocation allInvocations
allInvocationsEqual subpassLoad
'''.split())

# built-ins with side effects (never remove an initializer calling them)
IMPURE_FUNCTIONS = set(n for n in BUILTIN_FUNCTIONS if n.startswith(
    ('atomic', 'imageAtomic', 'imageStore', 'Emit', 'End', 'barrier',
     'memoryBarrier', 'groupMemoryBarrier'))) | {'imageStore'}

RESERVED = KEYWORDS | BUILTIN_TYPES | RESERVED_TYPES | BUILTIN_FUNCTIONS | _OPAQUE_MISC


def is_reserved(name):
    return (name in RESERVED or name.startswith('gl_') or '__' in name
            or bool(_OPAQUE_RE.match(name)))


SWIZZLE_RE = re.compile(r'^([xyzw]{1,4}|[rgba]{1,4}|[stpq]{1,4})$')
