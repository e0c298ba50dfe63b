"""The golden cases: name -> function producing the text that must equal
golden/<name>.  Regenerate explicitly with `python3 tests/glslmin/regen_golden.py`."""
import os

import support  # noqa: F401  (sets sys.path)
from glslmin_lib.analyse import Analysis
from glslmin_lib.cli import minify, readable
from glslmin_lib.lexer import lex
from glslmin_lib.parser import parse
from glslmin_lib.preprocess import preprocess
from glslmin_lib.printer import print_tu
from glslmin_lib.rename import rename
from glslmin_lib import rewrite


def _parse(name):
    return parse(preprocess(support.corpus_file(name)))


def _rel(path):
    return os.path.relpath(path, support.CORPUS)


def lexer_tokens(name):
    with open(support.corpus_file(name)) as f:
        toks = lex(f.read(), name)
    return ''.join('%d:%d %s %r\n' % (t.line, t.col, t.kind, t.text) for t in toks)


def preprocessed(name):
    return print_tu(_parse(name))


def stage(name, fn):
    tu = _parse(name)
    fn(tu)
    return print_tu(tu)


def renamed(*names):
    tus = [_parse(n) for n in names]
    rename([Analysis(tu) for tu in tus])
    return ''.join('// %s\n%s' % (n, print_tu(tu)) for n, tu in zip(names, tus))


CASES = {
    'lexer_literals.txt': lambda: lexer_tokens('literals.frag'),
    'lexer_expressions.txt': lambda: lexer_tokens('expressions.frag'),
    'preprocess_macros.frag': lambda: preprocessed('macros.frag'),
    'preprocess_include.frag': lambda: preprocessed('include_basic.frag'),
    'print_expressions.frag': lambda: preprocessed('expressions.frag'),
    'print_loops_switch.frag': lambda: preprocessed('loops_switch.frag'),
    'literals.frag': lambda: stage('literals.frag', rewrite.shorten_literals),
    'constructors.frag': lambda: stage('constructors.frag', rewrite.shorten_constructors),
    'constructors_overloads.frag': lambda: stage('overloads.frag', rewrite.shorten_constructors),
    'dead_code.frag': lambda: stage('dead_code.frag', rewrite.remove_dead),
    'merge_decls.frag': lambda: stage('merge_decls.frag', rewrite.merge_declarations),
    'prototypes.frag': lambda: stage('prototypes.frag', rewrite.drop_prototype_names),
    'rename_shadowing.frag': lambda: renamed('shadowing.frag'),
    'rename_structs.frag': lambda: renamed('structs.frag'),
    'rename_overloads.frag': lambda: renamed('overloads.frag'),
    'rename_interface_pair.txt': lambda: renamed('interface_pair.vert', 'interface_pair.frag'),
    'readable_include.frag': lambda: readable(support.corpus_file('include_basic.frag')),
    'readable_macros.frag': lambda: readable(support.corpus_file('macros.frag')),
}

for _n in support.corpus_shaders():
    CASES['full_' + _n] = (lambda n: lambda: minify(support.corpus_file(n)))(_n)
