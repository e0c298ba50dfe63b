"""Stage outputs compared with golden/ (regenerate: regen_golden.py)."""
import os
import unittest

import support
from golden_cases import CASES


class GoldenTest(unittest.TestCase):
    pass


def _make(name, fn):
    def test(self):
        path = os.path.join(support.GOLDEN, name)
        self.assertTrue(os.path.exists(path), 'missing golden %s (run regen_golden.py)' % name)
        with open(path) as f:
            expected = f.read()
        self.assertEqual(fn(), expected, 'output differs from golden/%s' % name)
    return test


for _name, _fn in CASES.items():
    setattr(GoldenTest, 'test_' + _name.replace('.', '_'), _make(_name, _fn))

if __name__ == '__main__':
    unittest.main()
