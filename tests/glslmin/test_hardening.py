"""Bad input never gives a traceback or unbounded memory/time; outputs are written in place
safely (issue 16, items 3 and 4). Each case here failed before its fix."""
import contextlib
import io
import os
import re
import stat
import sys
import tempfile
import threading
import time
import unittest
from unittest import mock

import support
from glslmin_lib import cli

LOCATED = re.compile(r'^(?P<file>[^\n]+):(?P<line>\d+):(?P<col>\d+): (?P<msg>[^\n]+)\n\Z')


def write(d, name, data):
    path = os.path.join(d, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path


class BadInputTest(unittest.TestCase):
    """file:line:col: message, exit 1, nothing else on stderr."""

    def located(self, files, main, line, col, message_part, *args):
        with tempfile.TemporaryDirectory() as d:
            for name, data in files.items():
                write(d, name, data)
            p = support.run_tool(*(list(args) + [os.path.join(d, main)]))
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertNotIn('Traceback', p.stderr)
        m = LOCATED.match(p.stderr)
        self.assertIsNotNone(m, repr(p.stderr))
        got = (int(m.group('line')), int(m.group('col')))
        self.assertEqual(got, (line, got[1] if col is None else col), p.stderr)
        self.assertIn(message_part, m.group('msg'))
        self.assertEqual(p.stdout, '')
        return m

    def test_non_utf8(self):
        self.located({'a.frag': b'#version 460\n// caf\xe9\nvoid main(){}\n'}, 'a.frag',
                     2, 7, 'not UTF-8')

    def test_non_utf8_through_include(self):
        m = self.located({'a.frag': '#version 460\n#include "lib/b.glsl"\nvoid main(){}\n',
                          'lib/b.glsl': b'float f;\n\xff\n'}, 'a.frag', 2, 1, 'not UTF-8')
        self.assertTrue(m.group('file').endswith('b.glsl'))

    def test_non_utf8_readable_mode_too(self):
        self.located({'a.frag': b'\xc3(\n'}, 'a.frag', 1, 1, 'not UTF-8', '--readable')

    def test_non_ascii_identifier(self):
        self.located({'a.frag': '#version 460\nout float \u00f6;\nvoid main(){}\n'}, 'a.frag',
                     2, 11, "unexpected character 'U+00F6'")

    def test_non_ascii_digit(self):
        self.located({'a.frag': '#version 460\nfloat x = \u00b2;\n'}, 'a.frag', 2, 11,
                     'unexpected character')

    def test_nul_byte(self):
        self.located({'a.frag': b'#version 460\nfloat\x00 x;\n'}, 'a.frag', 2, 6, 'U+0000')

    def test_bad_octal(self):
        self.located({'a.frag': '#version 460\nout float o;\nvoid main(){ o = 09; }\n'},
                     'a.frag', 3, 18, 'octal')

    def test_float_out_of_range(self):
        for lit in ('1e999999999', '1e-999999999', '1e' + '9' * 5000):
            self.located({'a.frag': '#version 460\nfloat o = %s;\n' % lit}, 'a.frag', 2, 11,
                          'literal')

    def test_integer_too_big(self):
        for lit in ('4294967296', '0x100000000', '0' + '7' * 12, '9' * 5000):
            self.located({'a.frag': '#version 460\nint o = %s;\n' % lit}, 'a.frag', 2, 9,
                         '32 bits')

    def test_if_negative_shift(self):
        self.located({'a.frag': '#version 460\n#if 1 << -1\n#endif\n'}, 'a.frag', 2, 7,
                     'shift count')

    def test_if_huge_shift_and_numbers(self):
        self.located({'a.frag': '#version 460\n#if 1 << 4294967295\n#endif\n'}, 'a.frag',
                     2, 7, 'shift count')
        self.located({'a.frag': '#version 460\n#if 99999999999999999999999\n#endif\n'},
                     'a.frag', 2, 5, '32 bits')

    def test_if_division_exact(self):
        # truncating division on exact integers (float division lost the last digits)
        ok = ('#version 460\n#if (3037000499 * 3037000499 - 1) / 3037000499 != 3037000498\n'
              '#error lost\n#endif\n')
        with tempfile.TemporaryDirectory() as d:
            p = support.run_tool(write(d, 'a.frag', ok))
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_include_dev_zero(self):
        t = time.time()
        self.located({'a.frag': '#version 460\n#include "/dev/zero"\n'}, 'a.frag', 2, 1,
                     'not a regular file')
        self.assertLess(time.time() - t, 20)

    def test_include_too_large(self):
        big = b'//' + b'x' * (4 << 20) + b'\n'
        self.located({'a.frag': '#version 460\n#include "big.glsl"\n', 'big.glsl': big},
                     'a.frag', 2, 1, 'larger than')

    def test_exponential_object_macros(self):
        lines = ['#version 460', '#define M0 x']
        lines += ['#define M%d M%d M%d' % (k, k - 1, k - 1) for k in range(1, 40)]
        t = time.time()
        self.located({'a.frag': '\n'.join(lines + ['M39', ''])}, 'a.frag', 42, 1,
                     'macro expansion')
        self.assertLess(time.time() - t, 30)

    def test_exponential_function_macros(self):
        src = '#version 460\n#define D(x) x x\nfloat a = %s1%s;\n' % ('D(' * 40, ')' * 40)
        t = time.time()
        self.located({'a.frag': src}, 'a.frag', 3, None, 'macro expansion')
        self.assertLess(time.time() - t, 30)

    def test_deep_nesting_is_an_error_not_a_crash(self):
        src = '#version 460\nfloat a = %s1.%s;\n' % ('(' * 100000, ')' * 100000)
        with tempfile.TemporaryDirectory() as d:
            p = support.run_tool(write(d, 'a.frag', src))
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertRegex(p.stderr, r'^[^\n]*a\.frag:1:1: nesting too deep[^\n]*\n\Z')

    def test_wide_expression_is_fine(self):
        # 20,000 terms in one sum: deep in the tree, within the limit
        src = '#version 460\nlayout(location=0) uniform float u;out float o;\n' \
              'void main(){o = %s;}\n' % '+'.join(['u'] * 20000)
        with tempfile.TemporaryDirectory() as d:
            p = support.run_tool(write(d, 'a.frag', src))
        self.assertEqual(p.returncode, 0, p.stderr)


class LocalsTimeTest(unittest.TestCase):
    """Renaming and dead-code removal are near-linear in the number of locals (20,000 locals
    took 62 s before: every local re-walked the name sequence from its start, and every dead
    link of a chain cost a whole analysis pass)."""

    @staticmethod
    def seconds(src):
        with tempfile.TemporaryDirectory() as d:
            path = write(d, 'a.frag', src)
            t = time.process_time()
            cli.minify(path)
            return time.process_time() - t

    @staticmethod
    def used_locals(n):
        body = ''.join('float v%d = float(%d) * u;\n' % (i, i) for i in range(n))
        sums = ''.join('o += v%d;\n' % i for i in range(n))
        return ('#version 460\nlayout(location=0) uniform float u;\n'
                'layout(location=0) out float o;\nvoid main() {\n' + body + sums + '}\n')

    @staticmethod
    def dead_chain(n):
        body = ''.join('float v%d = %s;\n' % (i, 'v%d + 1.' % (i - 1) if i else '1.')
                       for i in range(n))
        return '#version 460\nout float o;\nvoid main() {\n' + body + 'o = 1.;\n}\n'

    def test_used_locals_near_linear(self):
        small = self.seconds(self.used_locals(2500))
        big = self.seconds(self.used_locals(20000))
        # linear: 8x; quadratic: 64x. Generous for a loaded machine.
        self.assertLess(big, 24 * small + 1.0, (small, big))
        self.assertLess(big, 60)

    def test_dead_chain_near_linear(self):
        small = self.seconds(self.dead_chain(500))
        big = self.seconds(self.dead_chain(4000))
        self.assertLess(big, 24 * small + 1.0, (small, big))


class HeaderNamesTest(unittest.TestCase):
    def test_identifiers_valid_for_any_file_name(self):
        with tempfile.TemporaryDirectory() as d:
            a = write(d, 'my shader \u00f6.frag', '#version 460\nout vec4 o;void main(){o=vec4(1);}\n')
            b = write(d, 'post-fx.v2.vert', '#version 460\nvoid main(){gl_Position=vec4(0);}\n')
            out = os.path.join(d, 's.h')
            p = support.run_tool('--format', 'header', '-o', out, a, b)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(out, encoding='utf-8') as f:
                text = f.read()
        names = re.findall(r'^static const char (.*)\[\] =$', text, re.M)
        self.assertEqual(len(names), 2)
        for n in names:
            self.assertRegex(n, r'^[A-Za-z_][A-Za-z0-9_]*\Z')
        self.assertEqual(names[1], 'shader_post_fx_v2_vert')
        # the comment line holds the names without breaking the comment
        self.assertTrue(text.split('\n')[1] == '#pragma once')

    def test_same_name_in_two_folders_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            src = '#version 460\nvoid main(){gl_Position=vec4(0);}\n'
            a = write(d, 'x/p.vert', src)
            b = write(d, 'y/p.vert', src)
            out = os.path.join(d, 's.h')
            p = support.run_tool('--format', 'header', '-o', out, a, b)
            self.assertEqual(p.returncode, 1)
            self.assertRegex(p.stderr, r'^[^\n]*y/p\.vert:1:1: C identifier \'shader_p_vert\' '
                                       r'already taken by [^\n]*x/p\.vert[^\n]*\n\Z')
            self.assertFalse(os.path.exists(out))
            # two names that only differ in characters C cannot hold
            c = write(d, 'a b.vert', src)
            e = write(d, 'a-b.vert', src)
            p = support.run_tool('--format', 'header', '-o', out, c, e)
            self.assertEqual(p.returncode, 1)
            self.assertIn('already taken', p.stderr)


class OutputTest(unittest.TestCase):
    SRC = support.corpus_file('shadowing.frag')

    def run_with_umask(self, mask, *args):
        old = os.umask(mask)
        try:
            return support.run_tool(*args)
        finally:
            os.umask(old)

    def test_new_file_mode_follows_umask(self):
        with tempfile.TemporaryDirectory() as d:
            for mask, mode in ((0o022, 0o644), (0o027, 0o640), (0o002, 0o664)):
                out = os.path.join(d, 'o%o.frag' % mask)
                p = self.run_with_umask(mask, '-o', out, self.SRC)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), mode, oct(mask))
            sizes = os.path.join(d, 's.json')
            p = self.run_with_umask(0o022, '--sizes', sizes, self.SRC)
            self.assertEqual(stat.S_IMODE(os.stat(sizes).st_mode), 0o644)

    def test_replaced_file_keeps_its_mode(self):
        with tempfile.TemporaryDirectory() as d:
            out = write(d, 'o.frag', 'old')
            os.chmod(out, 0o604)
            p = support.run_tool('-o', out, self.SRC)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), 0o604)
            with open(out) as f:
                self.assertTrue(f.read().startswith('#version'))

    def test_symlink_written_through(self):
        with tempfile.TemporaryDirectory() as d:
            target = write(d, 'real/t.frag', 'old')
            link = os.path.join(d, 'link.frag')
            os.symlink(target, link)
            p = support.run_tool('-o', link, self.SRC)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(os.path.islink(link))
            with open(target) as f:
                self.assertTrue(f.read().startswith('#version'))
            self.assertEqual(sorted(os.listdir(os.path.join(d, 'real'))), ['t.frag'])

    def test_fifo_written_through(self):
        with tempfile.TemporaryDirectory() as d:
            fifo = os.path.join(d, 'pipe')
            os.mkfifo(fifo)
            got = []

            def read():
                with open(fifo, 'rb') as f:
                    got.append(f.read())
            reader = threading.Thread(target=read)
            reader.start()
            p = support.run_tool('-o', fifo, self.SRC)
            reader.join(30)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))
            self.assertTrue(got and got[0].startswith(b'#version'))
            self.assertEqual(os.listdir(d), ['pipe'])

    def test_directory_refused(self):
        with tempfile.TemporaryDirectory() as d:
            p = support.run_tool('-o', d, self.SRC)
            self.assertEqual(p.returncode, 1)
            self.assertRegex(p.stderr, r'^glslmin: cannot write [^\n]*: is a directory\n\Z')
            self.assertEqual(os.listdir(d), [])

    def test_unwritable_folder(self):
        p = support.run_tool('-o', '/nonexistent/dir/o.frag', self.SRC)
        self.assertEqual(p.returncode, 1)
        self.assertRegex(p.stderr, r'^glslmin: cannot write /nonexistent/dir/o\.frag: [^\n]+\n\Z')


class GuardTest(unittest.TestCase):
    def test_internal_error_is_one_line_exit_2(self):
        err = io.StringIO()
        with mock.patch.object(cli, 'minify', side_effect=ValueError('boom\nsecond line')), \
                contextlib.redirect_stderr(err), mock.patch.dict(os.environ, {}, clear=False):
            os.environ.pop('GLSLMIN_TRACEBACK', None)
            rc = cli.main([support.corpus_file('shadowing.frag')])
        self.assertEqual(rc, 2)
        self.assertEqual(err.getvalue(), 'glslmin: internal error: ValueError: boom second line\n')

    def test_usage_error_still_exit_2_with_usage(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = cli.main(['--nope', 'a.frag'])
        self.assertEqual(rc, 2)
        self.assertIn('usage:', err.getvalue())


if __name__ == '__main__':
    unittest.main()
