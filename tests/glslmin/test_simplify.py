"""The simplifying rewrites (tools/glslmin.md, 'Transformations'): each example and each
safety condition that stops it."""
import os
import tempfile
import unittest

import support
from glslmin_lib.cli import minify
from glslmin_lib.lexer import lex
from glslmin_lib.parser import parse
from glslmin_lib.printer import print_tu
from glslmin_lib.rewrite import remove_dead
from glslmin_lib.simplify import fold_constants, inline_constants, inline_single_use


def run(src, *fns, keep=()):
    tu = parse(lex(src, 'x.frag', keep_newlines=False))
    for fn in fns:
        fn(tu, keep)
    return print_tu(tu)


def body(src, *fns):
    """main's body after the rewrites (the declarations around it given by the test)."""
    out = run('uniform float u;uniform int k;out float o;void main(){%s}' % src, *fns)
    return out.split('void main(){', 1)[1][:-2]


def full(src, keep=()):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, 'x.frag')
        with open(p, 'wb') as f:
            f.write(src if isinstance(src, bytes) else src.encode())
        return minify(p, keep)


class FoldTest(unittest.TestCase):
    def fold(self, expr, decl='float'):
        return run('%s a=%s;' % (decl, expr), fold_constants).split('=', 1)[1][:-2]

    def test_folded(self):
        for expr, decl, out in [('2*3', 'int', '6'), ('1.+.5', 'float', '1.5'),
                                ('7/2', 'int', '3'), ('7%3', 'int', '1'),
                                ('1u<<4', 'uint', '16u'), ('(8+23)', 'int', '31'),
                                ('0.25*4.', 'float', '1.'), ('-(-2)', 'int', '2'),
                                ('float(3)', 'float', '3.'), ('float(-2)', 'float', '-2.'),
                                ('int(7)', 'int', '7'), ('uint(7)', 'uint', '7u'),
                                ('3>2', 'bool', 'true'), ('!false', 'bool', 'true'),
                                ('1.5==1.5', 'bool', 'true'), ('6-8', 'int', '-2')]:
            self.assertEqual(self.fold(expr, decl), out, expr)

    def test_not_folded(self):
        for expr, decl in [
                ('1./3.', 'float'),            # not exact in float32
                ('.1+.2', 'float'),            # .1 is not a float32 value
                ('2147483647+1', 'int'),       # overflow
                ('-7/2', 'int'),               # negative operands of / and %
                ('1<<31', 'int'),              # signed overflow
                ('0.*-1.', 'float'),           # the sign of a zero
                ('1.+2', 'float'),             # implicit conversion: leave to the compiler
                ('1e30*1e30', 'float'),        # beyond float32
                ('1.lf+2.lf', 'double'),       # doubles are left alone
                ('4294967295u+1u', 'uint'),    # uint overflow
                ('1u<<31', 'uint'),            # exact, but longer than it was
                ('float(16777217)', 'float'),  # not a float32 value
                ('int(2.)', 'int'), ('uint(-1)', 'uint')]:
            self.assertEqual(self.fold(expr, decl), expr.replace(' ', ''), expr)

    def test_logic_and_ternary(self):
        self.assertEqual(body('o=true?u:2.;', fold_constants), 'o=u;')
        self.assertEqual(body('o=false?u:2.;', fold_constants), 'o=2.;')
        self.assertEqual(body('bool b=false&&f();', fold_constants), 'bool b=false;')
        self.assertEqual(body('bool b=u>1.&&true;', fold_constants), 'bool b=u>1.;')
        self.assertEqual(body('bool b=u>1.&&false;', fold_constants), 'bool b=false;')
        # the left side has an effect: it must still run
        self.assertEqual(body('bool b=f()&&false;', fold_constants), 'bool b=f()&&false;')

    def test_layout_and_array_sizes(self):
        out = run('layout(location=(8+23)) uniform vec4 l[4*4];', fold_constants)
        self.assertEqual(out, 'layout(location=31)uniform vec4 l[16];\n')


class ConditionTest(unittest.TestCase):
    def test_constant_if(self):
        self.assertEqual(body('if(false)o=1.;o+=u;', fold_constants), 'o+=u;')
        self.assertEqual(body('if(true)o=1.;else o=2.;', fold_constants), 'o=1.;')
        self.assertEqual(body('if(false)o=1.;else{o=2.;o+=u;}', fold_constants),
                         'o=2.;o+=u;')
        self.assertEqual(body('if(1>2){o=1.;}', fold_constants), '')
        self.assertEqual(body('while(false){o=1.;}o=u;', fold_constants), 'o=u;')

    def test_kept_blocks(self):
        # a block that declares keeps its braces (scope); a switch body keeps its labels
        self.assertEqual(body('if(true){float a=u;o=a;}', fold_constants), '{float a=u;o=a;}')
        self.assertEqual(body('switch(k){case 0:o=1.;break;}', fold_constants),
                         'switch(k){case 0:o=1.;break;}')

    def test_braces(self):
        self.assertEqual(body('if(u>0.){o=1.;}else{o=2.;}', fold_constants),
                         'if(u>0.)o=1.;else o=2.;')
        self.assertEqual(body('for(int i=0;i<k;++i){o+=u;}', fold_constants),
                         'for(int i=0;i<k;++i)o+=u;')
        self.assertEqual(body('{o=u;}{o+=1.;}', fold_constants), 'o=u;o+=1.;')
        # assignments of a body joined by commas lose their braces; calls are not joined
        self.assertEqual(body('if(u>0.){o=1.;o*=u;}', fold_constants), 'if(u>0.)o=1.,o*=u;')
        self.assertEqual(body('if(u>0.){o=1.;f();}', fold_constants), 'if(u>0.){o=1.;f();}')
        # if(a){if(b)x;}else y; -- the printer keeps the else with the outer if
        self.assertEqual(body('if(u>0.){if(u>1.)o=1.;}else o=2.;', fold_constants),
                         'if(u>0.){if(u>1.)o=1.;}else o=2.;')


class ConstantInlineTest(unittest.TestCase):
    def test_single_use_constant(self):
        out = run('const float S=2.5;out float o;void main(){o=S;}', inline_constants,
                  remove_dead)
        self.assertEqual(out, 'out float o;void main(){o=2.5;}\n')

    def test_short_literal_many_uses(self):
        out = run('const float H=.5;out float o;void main(){o=H*H+H;}', inline_constants,
                  remove_dead)
        self.assertEqual(out, 'out float o;void main(){o=.5*.5+.5;}\n')

    def test_long_literal_many_uses_kept(self):
        src = 'const float P=3.14159265;out float o;void main(){o=P*P+P*P;}'
        self.assertEqual(run(src, inline_constants, remove_dead),
                         'const float P=3.14159265;out float o;void main(){o=P*P+P*P;}\n')
        # up to three uses the literal goes in (cheaper once compressed)
        src = 'const float P=3.14159265;out float o;void main(){o=P*P+P;}'
        self.assertEqual(run(src, inline_constants, remove_dead),
                         'out float o;void main(){o=3.14159265*3.14159265+3.14159265;}\n')

    def test_conditions(self):
        for src in ['const float X=1;out float o;void main(){o=X/2.;}',   # int literal
                    'float X=1.;out float o;void main(){X=2.;o=X;}',       # written
                    'uniform float X;out float o;void main(){o=X;}',       # not a constant
                    'const float X=1.;out float o;float f(){return X;}']:  # no entry point
            tu = parse(lex(src, 'x.frag', keep_newlines=False))
            self.assertEqual(inline_constants(tu), 0, src)

    def test_local_constant(self):
        self.assertEqual(body('const float h=.5;o=u*h+h;', inline_constants, remove_dead),
                         'o=u*.5+.5;')


class SingleUseTest(unittest.TestCase):
    def inl(self, src):
        return body(src, inline_single_use)

    def test_inlined(self):
        self.assertEqual(self.inl('float a=u*2.;o=a+1.;'), 'o=u*2.+1.;')
        self.assertEqual(self.inl('float a=u*2.;float b=u;o=a+b;'), 'o=u*2.+u;')
        self.assertEqual(self.inl('float a=u;o=k>0?1.:2.;o+=a;'), 'o=k>0?1.:2.;o+=u;')
        self.assertEqual(self.inl('float a=u,b=a*a;o=b;'), 'float a=u;o=a*a;')
        self.assertEqual(self.inl('float a=u;float b=a+1.;o=b;'), 'o=u+1.;')
        self.assertEqual(self.inl('float a=u;if(a>0.)o=1.;'), 'if(u>0.)o=1.;')
        self.assertEqual(self.inl('float a=u;o+=a;'), 'o+=u;')

    def test_not_inlined(self):
        for src in [
                'float a=o;o=1.;o+=a;',          # ...over a write of what it reads
                'float a=o*u;o++;o=a;',
                'float a=u;float u=o;o=a+u;o+=u;',   # a declaration would capture the name
                'float a=u;for(int i=0;i<k;++i)o+=a;',   # into a loop
                'float a=u;if(k>0)o=a;',         # into a branch
                'float a=1;o=a/2.;',             # the declaration converts the type
                'int a=k*2;o=float(a);o+=float(a);',     # used twice
                'float a=u;a+=1.;o=a;',          # written
                'float a=u;g(a);',               # an out argument perhaps
                'float a=o;g(o);o=a;',           # a call between, and it reads a global
                'float a=f();o=a;',              # an effect in the initializer
                'float a=u;o=f()+a;']:           # an effect before the use
            self.assertEqual(self.inl(src), src, src)

    def test_pure_user_function(self):
        src = ('uniform float u;out float o;float sq(float x){return x*x;}'
               'void main(){float a=sq(u);o=a;}')
        self.assertEqual(run(src, inline_single_use),
                         'uniform float u;out float o;float sq(float x){return x*x;}'
                         'void main(){o=sq(u);}\n')
        # a function that writes a global is not moved
        src = ('uniform float u;out float o;float g;float w(){g=1.;return u;}'
               'void main(){float a=w();o=g;o+=a;}')
        self.assertEqual(run(src, inline_single_use), print_tu(parse(lex(src, 'x'))))

    def test_swizzle_type_and_vectors(self):
        self.assertEqual(body('vec3 v=vec3(u);float a=v.x;o=a;', inline_single_use),
                         'o=vec3(u).x;')
        # a swizzle of the wrong size is another type
        self.assertEqual(body('vec2 v=vec3(u).xyz;o=v.x;', inline_single_use),
                         'vec2 v=vec3(u).xyz;o=v.x;')
        self.assertEqual(body('vec2 v=vec3(u).xy;o=v.x;', inline_single_use),
                         'o=vec3(u).xy.x;')


class EntryPointTest(unittest.TestCase):
    SRC = ('#version 460\nfloat helper(float x){return x*2.;}\nfloat unused(float x)'
           '{return x;}\nconst float K=3.;float other(){return K;}\n'
           'float entry(float x){return helper(x);}\n')

    def test_keep_entry_removes_what_it_does_not_reach(self):
        out = full(self.SRC, keep={'entry'})
        self.assertIn('entry(', out)
        self.assertNotIn('unused', out)
        self.assertNotIn('other', out)
        self.assertNotIn('3.', out)

    def test_without_entry_everything_stays(self):
        out = full(self.SRC)
        self.assertEqual(out.count('return'), 4)

    def test_bom_accepted(self):
        out = full(b'\xef\xbb\xbf#version 460\nout vec4 o;void main(){o=vec4(1);}\n')
        self.assertTrue(out.startswith('#version 460\n'))


class LayoutDefinesTest(unittest.TestCase):
    """Locations and sizes from a shared #define file fold to the plain numbers: a shader
    that names them costs not one byte more than one that writes the numbers."""

    def test_no_byte_cost(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, 'layout.glsl'), 'w') as f:
                f.write('#ifndef LAYOUT_GLSL\n#define LAYOUT_GLSL\n#pragma once\n'
                        '#define A_POSITION 0\n#define U_JOINTS 8\n#define JOINT_COUNT 23\n'
                        '#define U_LIGHTS (U_JOINTS + JOINT_COUNT + 9)\n'
                        '#define LIGHT_MAX 16\n#endif\n')
            named = os.path.join(d, 'named.vert')
            with open(named, 'w') as f:
                f.write('#version 460\n#include "layout.glsl"\n'
                        'layout(location = A_POSITION) in vec3 p;\n'
                        'layout(location = U_JOINTS) uniform mat4 j[JOINT_COUNT];\n'
                        'layout(location = U_LIGHTS) uniform vec4 l[LIGHT_MAX];\n'
                        'void main(){gl_Position=j[0]*vec4(p,1)+l[LIGHT_MAX-1];}\n')
            plain = os.path.join(d, 'plain.vert')
            with open(plain, 'w') as f:
                f.write('#version 460\nlayout(location = 0) in vec3 p;\n'
                        'layout(location = 8) uniform mat4 j[23];\n'
                        'layout(location = 40) uniform vec4 l[16];\n'
                        'void main(){gl_Position=j[0]*vec4(p,1)+l[15];}\n')
            a, b = minify(named), minify(plain)
        self.assertEqual(a, b)
        self.assertIn('location=40', a)


if __name__ == '__main__':
    unittest.main()
