#!/usr/bin/env python3
"""Rewrite tests/glslmin/golden/* from the current tool.  Run by hand only,
then review the diff: the tests never do this themselves."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import support  # noqa: E402
from golden_cases import CASES  # noqa: E402

if __name__ == '__main__':
    os.makedirs(support.GOLDEN, exist_ok=True)
    only = set(sys.argv[1:])
    for name, fn in sorted(CASES.items()):
        if only and name not in only:
            continue
        with open(os.path.join(support.GOLDEN, name), 'w', newline='\n') as f:
            f.write(fn())
        print('wrote', name)
