import os
import tempfile
import unittest

import support
from glslmin_lib import GlslError
from glslmin_lib.cli import minify
from glslmin_lib.parser import parse
from glslmin_lib.preprocess import preprocess, resolve_includes
from glslmin_lib.printer import print_tu


def pp_text(files, main):
    with tempfile.TemporaryDirectory() as d:
        for name, text in files.items():
            p = os.path.join(d, name)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            with open(p, 'w') as f:
                f.write(text)
        return print_tu(parse(preprocess(os.path.join(d, main))))


class PreprocessTest(unittest.TestCase):
    def test_object_like_macro(self):
        out = pp_text({'a.frag': '#define N 4\nint x=N*N;\n'}, 'a.frag')
        self.assertEqual(out, 'int x=4*4;\n')

    def test_function_like_macro(self):
        out = pp_text({'a.frag': '#define SQ(x) ((x)*(x))\nfloat y=SQ(a+1.);\n'}, 'a.frag')
        self.assertEqual(out, 'float y=(a+1.)*(a+1.);\n')

    def test_function_like_name_without_call_is_not_expanded(self):
        out = pp_text({'a.frag': '#define F(x) x\nint F;\n'}, 'a.frag')
        self.assertEqual(out, 'int F;\n')

    def test_nested_and_recursive_macros(self):
        out = pp_text({'a.frag': '#define A B+1\n#define B A*2\nint x=A;\n'}, 'a.frag')
        self.assertEqual(out, 'int x=A*2+1;\n')

    def test_paste(self):
        out = pp_text({'a.frag': '#define V(n) vec##n\nV(3) p;\n'}, 'a.frag')
        self.assertEqual(out, 'vec3 p;\n')

    def test_conditionals(self):
        src = ('#define A 2\n#if A > 1 && defined(A)\nint a;\n#elif 1\nint b;\n#else\nint c;\n'
               '#endif\n#ifndef A\nint d;\n#endif\n#ifdef A\nint e;\n#endif\n')
        self.assertEqual(pp_text({'a.frag': src}, 'a.frag'), 'int a;int e;\n')

    def test_version_and_extension_kept_on_own_lines(self):
        src = '#version 460 core\n#extension GL_ARB_x : enable\nint a;\n'
        self.assertEqual(pp_text({'a.frag': src}, 'a.frag'),
                         '#version 460 core\n#extension GL_ARB_x : enable\nint a;\n')

    def test_include_relative_once_nested(self):
        files = {'s/a.frag': '#include "lib/b.glsl"\n#include "lib/c.glsl"\nint a;\n',
                 's/lib/b.glsl': '#include "c.glsl"\nint b;\n',
                 's/lib/c.glsl': 'int c;\n'}
        self.assertEqual(pp_text(files, 's/a.frag'), 'int c;int b;int a;\n')

    def test_missing_include_is_located(self):
        with self.assertRaises(GlslError) as cm:
            pp_text({'a.frag': 'int a;\n  #include "nope.glsl"\n'}, 'a.frag')
        e = cm.exception
        self.assertTrue(e.file.endswith('a.frag'))
        self.assertEqual((e.line, e.col), (2, 3))
        self.assertIn('nope.glsl', e.message)

    def test_undefined_identifier_in_if(self):
        with self.assertRaises(GlslError) as cm:
            pp_text({'a.frag': '#if FOO\n#endif\n'}, 'a.frag')
        self.assertEqual((cm.exception.line, cm.exception.col), (1, 5))

    def test_driver_macro_rejected(self):
        with self.assertRaises(GlslError):
            pp_text({'a.frag': '#ifdef GL_ARB_bindless_texture\n#endif\n'}, 'a.frag')

    def test_unterminated_if(self):
        with self.assertRaises(GlslError):
            pp_text({'a.frag': '#if 1\nint a;\n'}, 'a.frag')

    def test_error_directive(self):
        with self.assertRaises(GlslError):
            pp_text({'a.frag': '#if 1\n#error no\n#endif\n'}, 'a.frag')

    def test_macro_bodies_survive_renaming(self):
        # the macro refers to a global and a parameter that are renamed
        out = minify(support.corpus_file('macros.frag'))
        ok, log, _ = support.compile_glsl(out, 'frag')
        self.assertTrue(ok, log)
        self.assertNotIn('#define', out)



def write_tree(d, files):
    for name, text in files.items():
        p = os.path.join(d, name)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, 'w') as f:
            f.write(text)


class ResolveIncludesTest(unittest.TestCase):
    """The text resolver the host scripts use: same files, same order, lines mapped back."""

    def test_text_and_origins(self):
        files = {'s/a.frag': '#version 460\n#include "lib/b.glsl"\n// #include "x.glsl"\n'
                             '/* #include "y.glsl"\n*/ #include "lib/c.glsl"\nint a;\n',
                 's/lib/b.glsl': '#include "c.glsl"\nint b;',
                 's/lib/c.glsl': 'int c;\n'}
        with tempfile.TemporaryDirectory() as d:
            write_tree(d, files)
            text, origins = resolve_includes(os.path.join(d, 's/a.frag'))
            rel = [(os.path.relpath(f, d), n) for f, n in origins]
        # c.glsl once (through b.glsl), includes in comments not followed, the comment's
        # closing tail kept on its own line
        self.assertEqual(text, '#version 460\nint c;\nint b;\n// #include "x.glsl"\n'
                               '/* #include "y.glsl"\n*/ \nint a;\n')
        self.assertEqual(rel, [('s/a.frag', 1), ('s/lib/c.glsl', 1), ('s/lib/b.glsl', 2),
                               ('s/a.frag', 3), ('s/a.frag', 4), ('s/a.frag', 5),
                               ('s/a.frag', 6)])

    def test_same_closure_as_the_preprocessor(self):
        # what the minifier embeds and what the text resolver gives parse to the same program
        path = support.corpus_file('include_twice.frag')
        text, _ = resolve_includes(path)
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, 'x.frag')
            with open(p, 'w') as f:
                f.write(text)
            self.assertEqual(print_tu(parse(preprocess(p))), print_tu(parse(preprocess(path))))

    def test_missing_include_is_located(self):
        with tempfile.TemporaryDirectory() as d:
            write_tree(d, {'a.frag': 'int a;\n #include "nope.glsl"\n'})
            with self.assertRaises(GlslError) as cm:
                resolve_includes(os.path.join(d, 'a.frag'))
        self.assertEqual((cm.exception.line, cm.exception.col), (2, 2))


if __name__ == '__main__':
    unittest.main()
