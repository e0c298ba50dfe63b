#!/usr/bin/python3
"""The music's size budget (issue 12): synth + player + song <= 8,000 packed bytes in
build/intro.exe, as the size ledger counts them from the packer's per-symbol report
(tools/lib/size_ledger.py, audio_entries). usage: size_budget.py BUILD_DIR"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))
from size_ledger import AUDIO_BUDGET, audio_entries  # noqa: E402

entries = dict(audio_entries(sys.argv[1]))
failures = 0
for part in ("synth", "player", "song"):
    value = entries.get(f"audio.{part}.packed", 0)
    ok = value > 0
    print(f"{'ok  ' if ok else 'FAIL'} {part}: {value} packed bytes ({entries.get(f'audio.{part}.unpacked', 0)} unpacked)")
    failures += not ok
total = entries.get("audio.total.packed")
ok = total is not None and total <= AUDIO_BUDGET
print(f"{'ok  ' if ok else 'FAIL'} synth + player + song: {total} packed bytes <= {AUDIO_BUDGET}")
failures += not ok
sys.exit(1 if failures else 0)
