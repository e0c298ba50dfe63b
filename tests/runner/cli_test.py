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
    # Issue 16: numbers and sizes as people write them, nothing else.
    (["render", "--size", "64x36", "--time", "nan", "--out", out], 2, "bad time"),
    (["render", "--size", "64x36", "--time", "inf", "--out", out], 2, "bad time"),
    (["render", "--size", "64x36", "--time", "1e999", "--out", out], 2, "bad time"),
    (["render", "--size", "64x36", "--time", "0x10", "--out", out], 2, "bad time"),
    (["render", "--size", "64x36", "--time", " 1", "--out", out], 2, "bad time"),
    (["render", "--size", "64x36", "--time", "1.5s", "--out", out], 2, "bad time"),
    (["render", "--size", "+64x+36", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", " 64x 36", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "64x36 ", "--time", "1", "--out", out], 2, "bad size"),
    (["render", "--size", "1x1", "--time", "1", "--out", out], 2, "16:9"),
    (["render", "--size", "1x360", "--time", "1", "--out", out], 2, "16:9"),
    (["render", "--size", "64x36", "--time", "1.0001", "--time", "1.0002", "--out", out], 2, "same file name"),
    (["render", "--size", "64x36", "--time", "1\n2\x01", "--out", out], 2, "'1\\x0A2\\x01'"),
    (["video", "--size", "64x36", "--fps", "nan", "--out", os.path.join(out, "v.mp4")], 2, "bad fps"),
    (["video", "--size", "64x36", "--fps", "30", "--from", "nan", "--out", os.path.join(out, "v.mp4")], 2, "bad --from"),
    (["video", "--size", "64x36", "--fps", "30", "--to", "nan", "--out", os.path.join(out, "v.mp4")], 2, "bad --to"),
    (["bench", "--size", "64x36", "--frames", "nan"], 2, "bad frame count"),
    (["dump", "brdf-lut", "--out", os.path.join(out, "no-such-folder", "lut.pfm")], 2, "no-such-folder"),
    (["dump", "brdf-lut", "--out", os.path.join(a_file, "lut.pfm")], 2, "not a folder"),
    (["dump", "brdf-lut", "--out", out], 2, "is a folder"),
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

# And good command lines work, naming the files as documented: -0 and an underflowing 1e-50
# are the instant 0 (issue 16: they were "_-0.000.png" and "bad time").
GOOD = [
    (["--time", "12.5"], ["intro_egl_64x36_12.500.png"]),
    (["--time", "-0"], ["intro_egl_64x36_0.000.png"]),
    (["--time", "1e-50", "--time", "+2.5e0"], ["intro_egl_64x36_0.000.png", "intro_egl_64x36_2.500.png"]),
]
for extra, names in GOOD:
    good_out = tempfile.mkdtemp(prefix="good-", dir=out)
    r = subprocess.run([runner, "render", "--size", "64x36", "--out", good_out] + extra,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ok = r.returncode == 0 and sorted(os.listdir(good_out)) == names
    print(f"{'ok  ' if ok else 'FAIL'} render {' '.join(extra)} writes {names}: exit {r.returncode}, "
          f"found {sorted(os.listdir(good_out))} {r.stderr.strip()[:100]}")
    failures += not ok

# A run that fails after creating its output folder leaves no empty folder behind (here: no GL).
made = os.path.join(out, "made-by-a-failing-run")
env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330")
r = subprocess.run([runner, "render", "--size", "64x36", "--time", "1", "--out", made],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
ok = r.returncode == 3 and not os.path.exists(made)
print(f"{'ok  ' if ok else 'FAIL'} a failed render removes the folder it created: exit {r.returncode}, "
      f"folder {'left' if os.path.exists(made) else 'gone'}")
failures += not ok
os.chmod(unwritable, 0o700)
print(f"{len(CASES) + 3 + len(GOOD) - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
