#!/usr/bin/python3
"""Bad command lines to intro-headless: one-line message, exit code 2; a GL context that cannot
be made: a message naming the back end, exit code 3. usage: cli_test.py RUNNER"""
import os
import subprocess
import sys
import tempfile

runner = sys.argv[1]
out = tempfile.mkdtemp(prefix="cli-")
unwritable = os.path.join(out, "locked")
os.makedirs(unwritable)
os.chmod(unwritable, 0o500)
a_file = os.path.join(out, "a_file")
open(a_file, "w").close()

CASES = [
    # (arguments, expected exit code, text the message must contain)
    ([], 2, "usage"),
    (["frobnicate"], 2, "unknown command"),
    (["render", "--size", "640x360", "--time", "1", "--out", out, "--bogus", "1"], 2, "unknown option"),
    (["render", "--size", "0x360", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "-640x360", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "9000x100", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "640x", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "640by360", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "640x360", "--time", "-1", "--out", out], 2, "outside the timeline"),
    (["render", "--size", "640x360", "--time", "99999", "--out", out], 2, "outside the timeline"),
    (["render", "--size", "640x360", "--time", "abc", "--out", out], 2, "bad time"),
    (["render", "--size", "640x360", "--out", out], 2, "--time"),
    (["render", "--time", "1", "--out", out], 2, "--size"),
    (["render", "--size", "640x360", "--time", "1"], 2, "--out"),
    (["render", "--size", "640x360", "--time", "1", "--out", a_file], 2, "not a folder"),
    (["render", "--backend", "vulkan", "--size", "64x36", "--time", "1", "--out", out], 2, "unknown back end"),
    (["render", "--scene", "nowhere", "--size", "64x36", "--time", "1", "--out", out], 2, "unknown scene"),
    (["render", "--size"], 2, "needs a value"),
    (["bench", "--size", "64x36", "--frames", "0"], 2, "bad frame count"),
    (["info", "extra"], 2, "unexpected argument"),
]
if os.geteuid() != 0:  # root writes anywhere: the permission case only means something otherwise
    CASES.append((["render", "--size", "64x36", "--time", "1", "--out", unwritable], 2, "not writable"))

failures = 0
for args, code, text in CASES:
    r = subprocess.run([runner] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    ok = r.returncode == code and text in r.stderr and (code != 2 or not args or len(lines) == 1)
    print(f"{'ok  ' if ok else 'FAIL'} exit {r.returncode} (want {code}): {' '.join(args) or '(none)'} -> {r.stderr.strip()[:100]}")
    failures += not ok

# No GL 4.6: the context request fails; the message names the back end, exit code 3.
for backend in ("egl", "osmesa"):
    env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330")
    r = subprocess.run([runner, "render", "--backend", backend, "--size", "64x36", "--time", "1", "--out", out],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    ok = r.returncode == 3 and backend in r.stderr
    print(f"{'ok  ' if ok else 'FAIL'} exit {r.returncode} (want 3): {backend} without GL 4.6 -> {r.stderr.strip()[:120]}")
    failures += not ok

# And a good command line works, naming the file as documented.
r = subprocess.run([runner, "render", "--size", "64x36", "--time", "12.5", "--out", out],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
expected = os.path.join(out, "intro_egl_64x36_12.500.png")
ok = r.returncode == 0 and os.path.exists(expected)
print(f"{'ok  ' if ok else 'FAIL'} render writes {os.path.basename(expected)}")
failures += not ok
os.chmod(unwritable, 0o700)
print(f"{len(CASES) + 3 - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
