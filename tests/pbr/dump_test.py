#!/usr/bin/env python3
"""`intro-headless dump`: every file it promises, in the layout README states.
usage: dump_test.py RUNNER OUT_DIR CONFIG_H"""
import os, re, shutil, subprocess, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

runner, out, config = sys.argv[1], sys.argv[2], sys.argv[3]
defines = dict(re.findall(r'#define (\w+)[ \t]+(\S+)', open(config).read()))
def value(name):
    v = defines[name]
    return int(value(v)) if v in defines else int(v)
LUT, PROBE, IRR = value('BRDF_LUT_SIZE'), value('PROBE_SIZE'), value('IRRADIANCE_SIZE')
PRE, LEVELS = value('PREFILTER_SIZE'), value('PREFILTER_LEVELS')
FACES = ['px', 'nx', 'py', 'ny', 'pz', 'nz']
failures = []

def check(ok, message):
    if not ok:
        failures.append(message)
        print('FAIL', message)

def read_pfm(path):
    with open(path, 'rb') as f:
        assert f.readline().strip() == b'PF'
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype='<f4' if scale < 0 else '>f4')
    return data.reshape(h, w, 3)  # file order: row 0 = first stored row (PFM's bottom)

def run(*args):
    return subprocess.run([runner, 'dump', *args], capture_output=True, text=True, timeout=test_time.scaled(240))

shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)

# Bad command lines: exit 2.
for args in ([], ['nothing', '--out', out], ['brdf-lut'], ['brdf-lut', 'probe', '--out', out],
             ['brdf-lut', '--size', '4x4', '--out', out]):
    check(run(*args).returncode == 2, f'dump {args} should exit 2')

# The BRDF table: first stored row = roughness ~ 0, column 0 = n.v ~ 0, B = 0.
r = run('brdf-lut', '--out', f'{out}/lut.pfm')
check(r.returncode == 0, 'dump brdf-lut: ' + r.stderr)
lut = read_pfm(f'{out}/lut.pfm')
check(lut.shape == (LUT, LUT, 3), f'LUT shape {lut.shape}')
check(np.all(lut[:, :, 2] == 0), 'LUT blue channel must be 0')
check(abs(lut[0, -1, 0] - 1) < 0.01 and lut[0, -1, 1] < 0.01, f'n.v 1, roughness 0: {lut[0, -1]}')
check(lut[0, 0, 1] > 0.5, f'n.v 0, roughness 0: bias {lut[0, 0, 1]} should be near 1')
check(lut[-1, -1, 0] < lut[0, -1, 0], 'scale at roughness 1 below roughness 0 (n.v 1)')
check(np.all(lut[:, :, 0] + lut[:, :, 1] <= 1 + 1e-3), 'scale + bias <= 1')

# Cubes: names, sizes, finite non-negative values.
for what, prefix, size, levels in (('probe', 'probe', PROBE, 1), ('irradiance', 'irradiance', IRR, 1),
                                   ('prefilter', 'prefilter', PRE, LEVELS)):
    d = f'{out}/{what}'
    r = run(what, '--out', d)
    check(r.returncode == 0, f'dump {what}: ' + r.stderr)
    for level in range(levels):
        for face in FACES:
            name = f'{prefix}_{face}.pfm' if levels == 1 else f'{prefix}_{face}_mip{level}.pfm'
            path = f'{d}/{name}'
            if not os.path.exists(path):
                check(False, f'missing {path}')
                continue
            img = read_pfm(path)
            s = size >> level
            check(img.shape == (s, s, 3), f'{name}: shape {img.shape}, want {s}x{s}')
            check(np.all(np.isfinite(img)) and img.min() >= 0, f'{name}: non-finite or negative')
    check(len(os.listdir(d)) == 6 * levels, f'{what}: {len(os.listdir(d))} files, want {6 * levels}')

# The prefiltered mip 0 is the probe (float16 both).
for face in FACES:
    a, b = read_pfm(f'{out}/probe/probe_{face}.pfm'), read_pfm(f'{out}/prefilter/prefilter_{face}_mip0.pfm')
    check(np.all(np.abs(a - b) <= np.abs(a) * 1.5 / 1024 + 1e-4), f'prefilter mip 0 != probe on {face}')
# Orientation: a face's texel row 0 is its image's top row (the file's last row). Then the top
# row of +x, left to right, continues into the +y face's last column, bottom to top (file order).
px = read_pfm(f'{out}/probe/probe_px.pfm').mean(axis=2)
py = read_pfm(f'{out}/probe/probe_py.pfm').mean(axis=2)
seam = np.abs(px[-1, :] - py[:, -1]).mean()
wrong = min(np.abs(px[-1, :] - py[::-1, -1]).mean(), np.abs(px[0, :] - py[:, -1]).mean())
print(f'seam +x/+y: mean |d| {seam:.4f}, other pairings {wrong:.4f}')
check(seam < wrong, 'probe face orientation: +x top row does not meet the +y face')

print('ok' if not failures else f'{len(failures)} failures')
sys.exit(1 if failures else 0)
