#!/usr/bin/python3
"""The compo package's fallback (build/intro-fallback.exe), run when an antivirus tool blocks the
packed exe: an ordinary exe as antivirus heuristics expect one: relocations, ASLR (dynamic
base) and DEP (NX compatible), a manifest that declares it DPI-aware and its Windows 10/11
support, imports only from the system DLLs the intro needs, no section both writable and
executable. It is not size-judged.
usage: fallback_checks.py EXE"""
import re
import sys

import pefile

ALLOWED = {"kernel32.dll", "user32.dll", "gdi32.dll", "opengl32.dll", "winmm.dll"}
failures = 0


def check(condition, text):
    global failures
    print(f"{'ok  ' if condition else 'FAIL'} {text}")
    failures += not condition


exe = sys.argv[1]
pe = pefile.PE(exe)
warnings = pe.get_warnings()
check(not warnings, f"{exe}: pefile reads it without warnings {warnings[:2]}")
dll = pe.OPTIONAL_HEADER.DllCharacteristics
check(dll & 0x0040, f"{exe}: dynamic base (ASLR)")
check(dll & 0x0100, f"{exe}: NX compatible (DEP)")
relocs = pe.OPTIONAL_HEADER.DATA_DIRECTORY[pefile.DIRECTORY_ENTRY["IMAGE_DIRECTORY_ENTRY_BASERELOC"]]
check(relocs.Size > 0 and not pe.FILE_HEADER.Characteristics & 0x0001,
      f"{exe}: has relocations ({relocs.Size} bytes) and is not marked RELOCS_STRIPPED")
rwx = [s.Name.rstrip(b"\0").decode() for s in pe.sections
       if s.Characteristics & 0x20000000 and s.Characteristics & 0x80000000]
check(not rwx, f"{exe}: no section both executable and writable {rwx}")
dlls = {d.dll.decode().lower() for d in getattr(pe, "DIRECTORY_ENTRY_IMPORT", [])}
check(dlls and dlls <= ALLOWED, f"{exe}: imports only from {sorted(ALLOWED)}: {sorted(dlls)}")
manifest = b""
resources = pe.DIRECTORY_ENTRY_RESOURCE.entries if hasattr(pe, "DIRECTORY_ENTRY_RESOURCE") else []
for entry in resources:
    if entry.id == pefile.RESOURCE_TYPE["RT_MANIFEST"]:
        for name in entry.directory.entries:
            for lang in name.directory.entries:
                d = lang.data.struct
                manifest = pe.get_data(d.OffsetToData, d.Size)
text = manifest.decode("utf-8", "replace")
check(re.search(r"<dpiAware[^>]*>\s*true\s*</dpiAware>", text), f"{exe}: manifest declares dpiAware true")
check("8e0f7a12-bfb3-4fe8-b9a5-48fd50a15a9a" in text, f"{exe}: manifest declares Windows 10/11 support")
check('level="asInvoker"' in text, f"{exe}: manifest asks for no elevation (asInvoker)")
print(f"{'all checks passed' if not failures else f'{failures} checks failed'}")
sys.exit(1 if failures else 0)
