import unittest
import struct
from decimal import Decimal
from fractions import Fraction

import support  # noqa: F401
from glslmin_lib.cli import minify
from glslmin_lib.parser import parse
from glslmin_lib.preprocess import preprocess
from glslmin_lib.printer import print_tu
from glslmin_lib.lexer import lex
from glslmin_lib import rewrite
from glslmin_lib.rewrite import shorten_number


def run(src, fn):
    tu = parse(lex(src, 'x.frag', keep_newlines=False))
    fn(tu)
    return print_tu(tu)


class LiteralTest(unittest.TestCase):
    def test_examples(self):
        for a, b in [('1.0', '1.'), ('0.50', '.5'), ('100000.', '1e5'), ('0.001', '.001'),
                     ('0.0001', '1e-4'), ('1.0f', '1.'), ('1.5F', '1.5'), ('2.0lf', '2.lf'),
                     ('0.0', '0.'), ('1e0', '1.'), ('123.456', '123.456'), ('1.5E+10', '15e9'),
                     ('00.250', '.25'), ('0x10', '16'), ('010', '8'), ('0x10U', '16u'),
                     ('0xFFFFFFFFu', '4294967295u'), ('0xFFFFFFFF', '0xffffffff'),
                     ('0x80000000', '0x80000000'), ('2147483647', '2147483647'), ('0', '0'),
                     ('true', 'true')]:
            self.assertEqual(shorten_number(a), b, a)

    def test_value_kept_exactly(self):
        import random
        rnd = random.Random(1)
        for _ in range(2000):
            digits = str(rnd.randrange(1, 10 ** rnd.randrange(1, 9)))
            exp = rnd.randrange(-12, 12)
            text = str(Decimal(digits).scaleb(exp))
            if 'E' not in text and '.' not in text:
                text += '.0'
            short = shorten_number(text)
            self.assertLessEqual(len(short), len(text))
            if Decimal(short) != Decimal(text.replace('E', 'e')):
                # a float literal may take a shorter spelling of the same float32, for
                # strtof and strtod-then-cast alike
                a, b = Fraction(Decimal(short)), Fraction(Decimal(text))
                self.assertEqual(struct.pack('<f', float(a)), struct.pack('<f', float(b)), text)
                self.assertEqual(rewrite.float32_of(a), rewrite.float32_of(b), text)
            # a double keeps its exact value
            dshort = shorten_number(text + 'lf')
            self.assertEqual(Decimal(dshort[:-2]), Decimal(text.replace('E', 'e')), text)

    def test_float32_spelling(self):
        for a, b in [('3.14159265', '3.1415927'), ('0.2270270270', '.22702703'),
                     ('43758.5453', '43758.547'), ('3.14159265lf', '3.14159265lf'),
                     ('0.1', '.1'), ('100000001.0', '1e8'),
                     ('16777217.0', '16777217.')]:  # the last one: a tie, kept
            self.assertEqual(shorten_number(a), b, a)
        # halfway between two float32 values: strtof and strtod-then-cast could disagree,
        # so the exact decimal stays
        half = Fraction(1) + Fraction(1, 2 ** 24)          # between 1 and 1+2^-23
        self.assertIsNone(rewrite.float32_of(half))

    def test_in_shader(self):
        self.assertEqual(run('float a=1.0+0.50*100000.0;', rewrite.shorten_literals),
                         'float a=1.+.5*1e5;\n')


class ConstructorTest(unittest.TestCase):
    def test_examples(self):
        c = rewrite.shorten_constructors
        self.assertEqual(run('vec3 a=vec3(1.,1.,1.);', c), 'vec3 a=vec3(1);\n')
        self.assertEqual(run('vec2 a=vec2(0.0,1.0);', c), 'vec2 a=vec2(0,1);\n')
        self.assertEqual(run('vec4 a=vec4(-1.,-1.,-1.,-1.);', c), 'vec4 a=vec4(-1);\n')
        self.assertEqual(run('vec2 a=vec2(1.,-1.);', c), 'vec2 a=vec2(1,-1);\n')

    def test_matrix_not_collapsed(self):
        c = rewrite.shorten_constructors
        self.assertEqual(run('mat2 m=mat2(1.,1.,1.,1.);', c), 'mat2 m=mat2(1,1,1,1);\n')

    def test_not_for_user_functions_and_non_float(self):
        c = rewrite.shorten_constructors
        self.assertEqual(run('float a=f(1.0,2.0);', c), 'float a=f(1.0,2.0);\n')
        self.assertEqual(run('float a=float(2.0);', c), 'float a=float(2.0);\n')
        self.assertEqual(run('int a=int(2.0);', c), 'int a=int(2.0);\n')

    def test_inexact_or_longer_kept(self):
        c = rewrite.shorten_constructors
        self.assertEqual(run('vec2 a=vec2(16777216.0,1e5);', c), 'vec2 a=vec2(16777216.0,1e5);\n')
        self.assertEqual(run('vec2 a=vec2(0.5,1.5);', c), 'vec2 a=vec2(0.5,1.5);\n')

    def test_partial_repeat_not_collapsed(self):
        c = rewrite.shorten_constructors
        self.assertEqual(run('vec3 a=vec3(1.,1.);', c), 'vec3 a=vec3(1,1);\n')
        self.assertEqual(run('vec3 a=vec3(x,x,x);', c), 'vec3 a=vec3(x,x,x);\n')


class DeadCodeTest(unittest.TestCase):
    def test_side_effects_and_interfaces_kept(self):
        tu = parse(preprocess(support.corpus_file('dead_code.frag')))
        rewrite.remove_dead(tu)
        out = print_tu(tu)
        for gone in ('unusedUniform', 'unusedGlobal', 'unusedConst', 'unusedHelper',
                     'onlyUsedByUnused', 'unusedCaller', 'float b', 'float c=', 'vec3 e',
                     'Unused'):
            self.assertNotIn(gone, out)
        for kept in ('keptByLocation', 'keptByBinding', 'sideEffect()', 'float d=',
                     'counter', 'used('):
            self.assertIn(kept, out)

    def test_no_main_keeps_functions(self):
        self.assertEqual(run('float f(){return 1.;}', rewrite.remove_dead),
                         'float f(){return 1.;}\n')

    def test_for_init_kept(self):
        out = run('void main(){for(int i=0;;){break;}}', rewrite.remove_dead)
        self.assertEqual(out, 'void main(){for(int i=0;;){break;}}\n')


class MergeTest(unittest.TestCase):
    def test_merge(self):
        m = rewrite.merge_declarations
        self.assertEqual(run('void f(){float a=1.;float b;int c;int d=c;}', m),
                         'void f(){float a=1.,b;int c,d=c;}\n')

    def test_qualifiers_must_match(self):
        m = rewrite.merge_declarations
        self.assertEqual(run('void f(){const float a=1.;float b;}', m),
                         'void f(){const float a=1.;float b;}\n')
        self.assertEqual(run('layout(location=0) in float a;layout(location=1) in float b;', m),
                         'layout(location=0)in float a;layout(location=1)in float b;\n')

    def test_not_across_scopes_or_statements(self):
        m = rewrite.merge_declarations
        self.assertEqual(run('void f(){float a;{float b;}a=1.;float c;}', m),
                         'void f(){float a;{float b;}a=1.;float c;}\n')


class FullPipelineTest(unittest.TestCase):
    def test_minified_corpus_compiles(self):
        for name in ('dead_code.frag', 'merge_decls.frag', 'constructors.frag'):
            out = minify(support.corpus_file(name))
            ok, log, _ = support.compile_glsl(out, 'frag')
            self.assertTrue(ok, name + '\n' + log)


if __name__ == '__main__':
    unittest.main()
