#!/usr/bin/python3
"""What the linked Win32 exe must be: PE32 i386, GUI subsystem, imports only from kernel32,
user32, gdi32, opengl32 and winmm (the sound, issue 12) (read with objdump, as README says), no C runtime, no TLS, no static
constructors (nothing would run them: there is no CRT start-up code), no relocations, fixed base.
usage: pe_checks.py EXE..."""
import subprocess
import sys

import pefile

from gpu_exports import GPU_EXPORTS, gpu_exports

ALLOWED = {"kernel32.dll", "user32.dll", "gdi32.dll", "opengl32.dll", "winmm.dll"}
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


for exe in sys.argv[1:]:
    dump = subprocess.run(["objdump", "-p", exe], stdout=subprocess.PIPE, text=True, check=True).stdout
    dlls = {line.split("DLL Name:")[1].strip().lower() for line in dump.splitlines() if "DLL Name:" in line}
    check(dlls and dlls <= ALLOWED, f"{exe}: imports only from {sorted(ALLOWED)}: {sorted(dlls)}")
    pe = pefile.PE(exe)
    check(pe.FILE_HEADER.Machine == 0x14C and pe.OPTIONAL_HEADER.Magic == 0x10B, f"{exe}: PE32 i386")
    exports = gpu_exports(pe)
    check(exports == {name: 1 for name in GPU_EXPORTS},
          f"{exe}: exports {', '.join(GPU_EXPORTS)} = 1 (hybrid-GPU laptops pick the discrete GPU): {exports}")
    check(pe.OPTIONAL_HEADER.Subsystem == 2, f"{exe}: Windows GUI subsystem")
    names = {s.Name.rstrip(b"\0").decode() for s in pe.sections}
    check(not names & {".ctors", ".init_array", ".CRT", ".tls", ".reloc"},
          f"{exe}: no constructor, CRT, TLS or relocation sections: {sorted(names)}")
    tls = pe.OPTIONAL_HEADER.DATA_DIRECTORY[pefile.DIRECTORY_ENTRY["IMAGE_DIRECTORY_ENTRY_TLS"]]
    check(tls.VirtualAddress == 0, f"{exe}: no TLS directory")
    check(not pe.OPTIONAL_HEADER.DllCharacteristics & 0x40, f"{exe}: no dynamic base (fixed at 0x{pe.OPTIONAL_HEADER.ImageBase:x})")
    imported = {(d.dll.decode().lower(), i.name.decode()) for d in getattr(pe, "DIRECTORY_ENTRY_IMPORT", [])
                for i in d.imports if i.name}
    check(("user32.dll", "SetProcessDPIAware") in imported,
          f"{exe}: imports user32!SetProcessDPIAware (DPI-aware: the real desktop size at 125 %/150 %)")
    if hasattr(pe, "DIRECTORY_ENTRY_IMPORT"):
        crt = [i.name.decode() for d in pe.DIRECTORY_ENTRY_IMPORT for i in d.imports if i.name and
               i.name.decode() in ("malloc", "printf", "memset", "memcpy", "sinf", "_initterm", "__getmainargs")]
        check(not crt, f"{exe}: no C runtime functions imported {crt}")

print(f"{'all checks passed' if not failures else f'{failures} checks failed'}")
sys.exit(1 if failures else 0)
