#!/usr/bin/python3
"""The packed exes: a PE that pefile loads fully without a single warning, importing from
kernel32 only (the stub resolves the intro's own imports), and build/intro.exe within the
64 kB compo limit. usage: packed_checks.py LIMIT_EXE [OTHER_PACKED_EXE...]"""
import os
import sys

import pefile

from gpu_exports import GPU_EXPORTS, gpu_exports

LIMIT = 65536
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


for index, exe in enumerate(sys.argv[1:]):
    size = os.path.getsize(exe)
    if index == 0:
        check(size <= LIMIT, f"{exe}: {size} bytes <= {LIMIT} ({LIMIT - size} to spare)")
    pe = pefile.PE(exe)
    pe.full_load()
    warnings = pe.get_warnings()
    check(not warnings, f"{exe}: pefile warnings: {warnings or 'none'}")
    check(pe.FILE_HEADER.Machine == 0x14C and pe.OPTIONAL_HEADER.Magic == 0x10B, f"{exe}: PE32 i386")
    exports = gpu_exports(pe)
    check(exports == {name: 1 for name in GPU_EXPORTS},
          f"{exe}: exports {', '.join(GPU_EXPORTS)} = 1 (hybrid-GPU laptops pick the discrete GPU): {exports}")
    dlls = sorted(d.dll.decode().lower() for d in getattr(pe, "DIRECTORY_ENTRY_IMPORT", []))
    check(dlls == ["kernel32.dll"], f"{exe}: imports from kernel32 only: {dlls}")
    check(pe.OPTIONAL_HEADER.SizeOfHeaders <= pe.OPTIONAL_HEADER.AddressOfEntryPoint,
          f"{exe}: SizeOfHeaders {pe.OPTIONAL_HEADER.SizeOfHeaders:#x} <= entry point "
          f"{pe.OPTIONAL_HEADER.AddressOfEntryPoint:#x}")
    entry_section = pe.get_section_by_rva(pe.OPTIONAL_HEADER.AddressOfEntryPoint)
    check(entry_section is not None and entry_section.Characteristics & 0x20000000,
          f"{exe}: the entry point lies in an executable section")

print("all checks passed" if not failures else f"{failures} checks failed")
sys.exit(1 if failures else 0)
