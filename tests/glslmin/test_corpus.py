"""Every corpus shader: the minified output compiles wherever the input
does, is strictly smaller, and (for most) has the same SPIR-V."""
import unittest

import support
from glslmin_lib.cli import minify, readable

# shaders whose SPIR-V must be identical up to names (no dead code in them)
SAME_SPIRV = ['arrays.frag', 'constructors.frag', 'expressions.frag', 'inout_params.frag',
              'literals.frag', 'loops_switch.frag', 'macros.frag', 'overloads.frag',
              'shadowing.frag', 'structs.frag', 'swizzles.frag', 'compute_blur.comp',
              'compute_particles.comp', 'uniform_blocks.vert', 'include_basic.frag',
              'interface_pair.vert', 'geometry.geom', 'merge_decls.frag', 'prototypes.frag']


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
        if name in SAME_SPIRV:
            a, b = support.spirv_profile(spv_in), support.spirv_profile(spv_out)
            diff = {k: (a[k], b[k]) for k in set(a) | set(b) if a[k] != b[k]}
            self.assertEqual(diff, {}, name + ': SPIR-V differs')


def _make(name):
    return lambda self: self.check(name)


for _n in support.corpus_shaders():
    setattr(CorpusTest, 'test_' + _n.replace('.', '_'), _make(_n))

if __name__ == '__main__':
    unittest.main()
