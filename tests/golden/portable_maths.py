#!/usr/bin/python3
"""No native binary that computes a pixel calls glibc's float maths.

    portable_maths.py BINARY... [--tests BINARY...]

glibc chooses its sinf, expf, powf ... when the program loads, by the CPU's features (FMA,
AVX2), so a precalc computed through them may differ in the last bit between two machines.
The native builds take those names from src/platform/native/portable_math.cpp instead (the
linker's --wrap, CMakeLists.txt): a binary whose dynamic symbol table still asks libm for one
of them missed the redirection. Exit 1 naming the binary and the functions. The binaries after
--tests may call the double functions (their references: the core computes in float only)."""
import re
import subprocess
import sys

# libm's functions with more than one implementation chosen by CPU (glibc 2.36,
# sysdeps/x86_64/fpu/multiarch), and the float ones the core calls.
FLOAT = {"sinf", "cosf", "sincosf", "tanf", "asinf", "acosf", "atanf", "atan2f", "expf", "exp2f",
         "logf", "log2f", "powf"}
DOUBLE = {name[:-1] for name in FLOAT}


def imported(binary):
    out = subprocess.run(["nm", "-D", "--undefined-only", binary], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    if out.returncode != 0:
        sys.exit(f"FAIL: nm {binary}: {out.stderr.strip()}")
    return {re.split("@", line.split()[-1])[0] for line in out.stdout.splitlines() if line.strip()}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    failures, watched = 0, FLOAT | DOUBLE
    for binary in sys.argv[1:]:
        if binary == "--tests":
            watched = FLOAT
            continue
        leaks = sorted(imported(binary) & watched)
        if leaks:
            failures += 1
            print(f"FAIL {binary}: calls libm's {', '.join(leaks)} (CPU-dependent versions)")
        else:
            print(f"ok   {binary}: no CPU-dependent libm function")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
