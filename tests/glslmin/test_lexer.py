import unittest

import support  # noqa: F401
from glslmin_lib import GlslError
from glslmin_lib.lexer import lex


def texts(src):
    return [(t.kind, t.text) for t in lex(src, keep_newlines=False)[:-1]]


class LexerTest(unittest.TestCase):
    def test_numbers(self):
        self.assertEqual(texts('1.0 .5 1e5 2.5E-3f 1.0lf 0x1Fu 010 7u 3.'),
                         [('num', x) for x in
                          ['1.0', '.5', '1e5', '2.5E-3f', '1.0lf', '0x1Fu', '010', '7u', '3.']])

    def test_operators_longest_match(self):
        self.assertEqual([t for _, t in texts('a<<=b>>c++ + ++d^^e##f')],
                         ['a', '<<=', 'b', '>>', 'c', '++', '+', '++', 'd', '^^', 'e', '##', 'f'])

    def test_comments_and_positions(self):
        toks = lex('a /* x\n y */ b // c\n  d')
        self.assertEqual([(t.text, t.line, t.col) for t in toks if t.kind != 'eof'],
                         [('a', 1, 1), ('b', 2, 7), ('\n', 2, 13), ('d', 3, 3)])

    def test_line_continuation(self):
        self.assertEqual([t for _, t in texts('#define A 1 \\\n + 2')],
                         ['#', 'define', 'A', '1', '+', '2'])

    def test_bad_character_located(self):
        with self.assertRaises(GlslError) as cm:
            lex('a\n  b $', 'f.frag')
        self.assertEqual(str(cm.exception), "f.frag:2:5: unexpected character '$'")

    def test_bad_number_located(self):
        with self.assertRaises(GlslError) as cm:
            lex('x = 1.0q;', 'f.frag')
        self.assertEqual((cm.exception.line, cm.exception.col), (1, 5))

    def test_unterminated_comment(self):
        with self.assertRaises(GlslError):
            lex('a /* b', 'f.frag')


if __name__ == '__main__':
    unittest.main()
