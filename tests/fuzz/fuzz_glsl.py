"""Grammar-aware mutants of the project's shaders for the minifier's fuzz target (fuzz.py glslmin).

The shader is split into GLSL tokens (directives, comments, numbers, identifiers, operators);
a mutation edits tokens, so most mutants are still nearly GLSL and reach the parser, the
rewrites and the renamer rather than stopping at the first character. Text is kept as str with
undecodable bytes as surrogate escapes, so a mutant can hold bytes that are not UTF-8."""
import os
import re

TOKEN = re.compile(r"""
    (?P<pp>^[ \t]*\#[^\n]*)
  | (?P<comment>//[^\n]*|/\*.*?\*/)
  | (?P<ws>\s+)
  | (?P<num>0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?[a-zA-Z]*)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<op><<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|[-+*/%&|^]=|[-+*/%<>=!~&|^?:;,.(){}\[\]])
  | (?P<other>.)
""", re.M | re.S | re.X)

# Literals at the edges of what the lexer, the literal rewrite and Decimal arithmetic take.
EDGE_NUMBERS = ["09", "08.5", "0x", "0xG", "1e999999999", "1e-999999999", "4294967296", "4294967295u",
                "4294967296u", "2147483648", "0xFFFFFFFFF", "1.0lf", "1.e", "1e+", ".", "0.", "1.5e38",
                "3.5e38", "1e-46", "00000000000000000000001", "1" * 400, "0x" + "F" * 40, "1.0F",
                "1.0LF", "1u2", "0b101"]
KEYWORDS = ["float", "int", "uint", "bool", "void", "return", "if", "else", "for", "while", "uniform",
            "in", "out", "inout", "struct", "layout", "const", "discard", "break", "continue", "vec4",
            "mat3", "sampler2D", "gl_Position", "gl_FragCoord", "main", "true", "switch", "case",
            "default", "precision", "highp", "shared", "buffer", "coherent", "length", "texture",
            "asm", "class", "goto", "__x", "gl_reserved", "defined"]
OPERATORS = ["+", "-", "*", "/", "%", "<<", ">>", "<", ">", "<=", ">=", "==", "!=", "&", "|", "^",
             "&&", "||", "^^", "=", "+=", "<<=", "?", ":", ",", ".", "++", "--", "!", "~", ";"]
INSERTIONS = ["\udcff\udcfe", "\udcc3", "\u00f6", "\x00", "\u2028", "\t\f\v", "\\\n", "/*", "\"",
              "'", "@", "$", "`", "\ufeff", "\r", "\\"]
# Directives at the edges of the preprocessor (expansion, #if arithmetic, includes).
DIRECTIVES = [
    '#include "/dev/zero"',
    '#include "{self}"',
    '#include "missing.glsl"',
    '#include "."',
    '#include "../../../../../../etc/passwd"',
    '#include <layout.glsl>',
    '#include "layout.glsl',
    '#include',
    '#if 1 << -1\n#endif',
    '#if 1 << 64\n#endif',
    '#if 1 / 0\n#endif',
    '#if 1 % 0\n#endif',
    '#if -9223372036854775808 / -1\n#endif',
    '#if 99999999999999999999999\n#endif',
    '#if 0x\n#endif',
    '#if (((((((((((((((((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))))))))))))\n#endif',
    '#if ' + '(' * 3000 + '1' + ')' * 3000 + '\n#endif',
    '#if 1',
    '#endif',
    '#else',
    '#elif 1',
    '#ifdef',
    '#if defined(\n#endif',
    '#define A A A',
    '#define f(x, x) x',
    '#define g(x) g(x) g(x)\ng(1)',
    '#define defined 1',
    '#undef __VERSION__',
    '#define __LINE__ 3',
    '#line 4294967296',
    '#line -1',
    '#version 999',
    '#version',
    '#extension all : require',
    '#pragma optimize(',
    '#error stop here',
    '#define X0 a\n' + '\n'.join('#define X%d X%d X%d' % (i, i - 1, i - 1) for i in range(1, 40)) + '\nfloat q = X39;',
    '#define C(a, b) a ## b\nint C(,) = 1;',
    '#define S(x) #x\n',
]


def tokens(text):
    return [(m.lastgroup, m.group()) for m in TOKEN.finditer(text)]


def join(toks):
    return "".join(t for _, t in toks)


def significant(toks, kinds=None):
    return [i for i, (k, _) in enumerate(toks) if k not in ("ws", "comment") and (kinds is None or k in kinds)]


def mutate(text, rng, self_name):
    """(label, mutant text) of `text` (a shader called `self_name`)."""
    toks = tokens(text)
    sig = significant(toks)
    if len(sig) < 2:  # (a truncated mutant mutated again)
        return "%r appended" % "}", text + "}"
    kind = rng.choices(
        ["delete", "duplicate", "swap", "identifier", "number", "operator", "bracket", "insert",
         "directive", "truncate", "nest", "locals", "line", "two"],
        weights=[4, 3, 3, 5, 4, 3, 3, 3, 6, 2, 1, 1, 2, 3])[0]
    if kind == "two":  # two mutations in a row
        label1, text = mutate(text, rng, self_name)
        label2, text = mutate(text, rng, self_name)
        return label1 + "; then " + label2, text
    if kind == "delete":
        i = rng.choice(sig)
        return "token %d %r deleted" % (i, toks[i][1][:40]), join(toks[:i] + toks[i + 1:])
    if kind == "duplicate":
        i = rng.choice(sig)
        return "token %d %r doubled" % (i, toks[i][1][:40]), join(toks[:i + 1] + [("ws", " "), toks[i]] + toks[i + 1:])
    if kind == "swap":
        k = rng.randrange(len(sig) - 1)
        i, j = sig[k], sig[k + 1]
        toks[i], toks[j] = toks[j], toks[i]
        return "tokens %d and %d swapped (%r, %r)" % (i, j, toks[j][1][:20], toks[i][1][:20]), join(toks)
    if kind == "identifier":
        ids = significant(toks, ("id",)) or sig
        i = rng.choice(ids)
        others = sorted({toks[j][1] for j in ids})
        new = rng.choice(others + KEYWORDS + ["\u00f6", "a\u00e9b", "_" * 300, "gl_" + toks[i][1]])
        old, toks[i] = toks[i][1], ("id", new)
        return "identifier %r at token %d -> %r" % (old, i, new[:40]), join(toks)
    if kind == "number":
        nums = significant(toks, ("num",)) or sig
        i = rng.choice(nums)
        new = rng.choice(EDGE_NUMBERS)
        old, toks[i] = toks[i][1], ("num", new)
        return "literal %r at token %d -> %r" % (old, i, new[:40]), join(toks)
    if kind == "operator":
        ops = significant(toks, ("op",)) or sig
        i = rng.choice(ops)
        new = rng.choice(OPERATORS)
        old, toks[i] = toks[i][1], ("op", new)
        return "operator %r at token %d -> %r" % (old, i, new), join(toks)
    if kind == "bracket":
        brackets = [i for i in sig if toks[i][1] in "(){}[];"] or sig
        i = rng.choice(brackets)
        return "%r at token %d dropped" % (toks[i][1], i), join(toks[:i] + toks[i + 1:])
    if kind == "insert":
        i = rng.randrange(len(toks) + 1)
        new = rng.choice(INSERTIONS)
        return "%r inserted at token %d" % (new, i), join(toks[:i] + [("other", new)] + toks[i:])
    if kind == "directive":
        lines = text.split("\n")
        # After #version (which must come first) unless the mutation is about #version itself.
        at = rng.randrange(1, len(lines) + 1)
        new = rng.choice(DIRECTIVES).replace("{self}", self_name)
        return "line %d: %r inserted" % (at + 1, new[:60]), "\n".join(lines[:at] + [new] + lines[at:])
    if kind == "truncate":
        i = rng.choice(sig)
        return "cut before token %d %r" % (i, toks[i][1][:40]), join(toks[:i])
    if kind == "nest":
        depth = rng.choice([200, 1000, 5000])
        exprs = [i for i in sig if toks[i][0] in ("id", "num")] or sig
        i = rng.choice(exprs)
        if rng.random() < 0.5:
            new = "(" * depth + toks[i][1] + ")" * depth
            label = "%r wrapped in %d parentheses" % (toks[i][1], depth)
        else:
            new = "-" * depth + toks[i][1] if toks[i][0] == "num" else "+" * depth + toks[i][1]
            label = "%r behind %d unary operators" % (toks[i][1], depth)
        toks[i] = ("other", new)
        return label, join(toks)
    if kind == "locals":
        m = re.search(r"void\s+main\s*\(\s*\)\s*\{", text)
        if not m:
            return mutate(text, rng, self_name)
        count = rng.choice([100, 300, 3000])
        chained = rng.random() < 0.5  # each used by the next, or all unused (dead code)
        body = "".join("float v%d = %s;" % (n, "v%d + 1.0" % (n - 1) if chained and n else "%d.0" % n)
                       for n in range(count))
        return ("%d locals added to main%s" % (count, ", each used by the next" if chained else ""),
                text[:m.end()] + body + text[m.end():])
    # line: one line deleted or repeated
    lines = text.split("\n")
    at = rng.randrange(len(lines))
    if rng.random() < 0.5:
        return "line %d deleted" % (at + 1), "\n".join(lines[:at] + lines[at + 1:])
    return "line %d repeated" % (at + 1), "\n".join(lines[:at + 1] + lines[at:])


def inline_includes(path, seen=None):
    """The shader at `path` with `#include "x"` replaced by x (relative, once each), as glslmin
    documents: what glslangValidator can check. An include that cannot be resolved stays (and
    glslangValidator then rejects the input, so nothing is claimed about it)."""
    seen = set() if seen is None else seen
    folder = os.path.dirname(path)
    out = []
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        text = f.read()
    for line in text.split("\n"):
        m = re.match(r'\s*#\s*include\s+"([^"/]+)"\s*$', line)
        target = os.path.join(folder, m.group(1)) if m else None
        if target and os.path.isfile(target) and not os.path.islink(target):
            if target not in seen:
                seen.add(target)
                out.append(inline_includes(target, seen))
            continue
        out.append(line)
    return "\n".join(out)
