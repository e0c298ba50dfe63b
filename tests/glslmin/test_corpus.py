"""Every corpus shader: the minified output compiles wherever the input
does, is strictly smaller, and computes the same (optimized SPIR-V)."""
import unittest

import support
from glslmin_lib.cli import minify, readable

# Every corpus shader that compiles must compute the same thing after minifying: the SPIR-V of
# input and output, each through `spirv-opt -O` (inlining, SSA, constant folding, dead code),
# must be the same instruction multiset up to ids and names (support.optimized_spirv). Where
# the optimizer cannot see that two forms are equal, the shader is listed here with the reason,
# and only its constant values are compared.
OPTIMIZER_BLIND = {
    # float(1.lf + .5lf + 1e6lf) inlined into a float expression is folded by glslang at
    # compile time; in the input the double local is converted at run time (OpFConvert,
    # which spirv-opt does not fold). Same value, 1000001.5.
    'literals.frag',
}


def constant_values(disassembly):
    import re
    return sorted(re.findall(r'= OpConstant %\d+ (\S+)', disassembly))


@unittest.skipUnless(support.GLSLANG, 'glslangValidator not found')
class CorpusTest(unittest.TestCase):
    def test_corpus_size(self):
        self.assertGreaterEqual(len(support.corpus_shaders()), 20)

    def check(self, name):
        stage = name.rsplit('.', 1)[1]
        path = support.corpus_file(name)
        with open(path) as f:
            raw = f.read()
        # our include convention is unknown to glslang: compile the resolved form
        source = readable(path)
        ok_in, log_in, spv_in = support.compile_glsl(source, stage, spirv=True)
        out = minify(path)
        if '#include' not in raw:
            self.assertLess(len(out), len(raw))
        self.assertLess(len(out), len(source))
        if not ok_in:
            return
        ok, log, spv_out = support.compile_glsl(out, stage, spirv=True)
        self.assertTrue(ok, '%s: minified output does not compile:\n%s\n%s' % (name, log, out))
        ok_r, log_r, _ = support.compile_glsl(readable(path), stage)
        self.assertTrue(ok_r, log_r)
        ok_a, log_a, opt_in = support.optimized_spirv(source, stage)
        ok_b, log_b, opt_out = support.optimized_spirv(out, stage)
        self.assertTrue(ok_a and ok_b, log_a + log_b)
        if name in OPTIMIZER_BLIND:
            self.assertEqual(set(constant_values(opt_in)), set(constant_values(opt_out)))
            return
        a, b = support.spirv_dis_profile(opt_in), support.spirv_dis_profile(opt_out)
        diff = {k: (a[k], b[k]) for k in set(a) | set(b) if a[k] != b[k]}
        self.assertEqual(diff, {}, name + ': optimized SPIR-V differs')

    def test_comparison_sees_a_changed_computation(self):
        # the check itself: one constant changed, or one operation, must show
        src = readable(support.corpus_file('expressions.frag'))
        out = minify(support.corpus_file('expressions.frag'))
        _, _, ref = support.optimized_spirv(src, 'frag')
        for bad in (out.replace('*', '+', 1), out.replace('2', '3', 1)):
            self.assertNotEqual(bad, out)
            ok, log, got = support.optimized_spirv(bad, 'frag')
            self.assertTrue(ok, log + bad)
            self.assertNotEqual(support.spirv_dis_profile(ref), support.spirv_dis_profile(got))


def _make(name):
    return lambda self: self.check(name)


for _n in support.corpus_shaders():
    setattr(CorpusTest, 'test_' + _n.replace('.', '_'), _make(_n))

if __name__ == '__main__':
    unittest.main()
