"""Shared helpers of the glslmin tests."""
import collections
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, 'tools', 'glslmin')
CORPUS = os.path.join(HERE, 'corpus')
GOLDEN = os.path.join(HERE, 'golden')
STAGES = ('vert', 'frag', 'comp', 'geom', 'tesc', 'tese')

sys.path.insert(0, os.path.join(ROOT, 'tools'))

GLSLANG = os.environ.get('GLSLANG_VALIDATOR') or shutil.which('glslangValidator')
SPIRV_OPT = shutil.which('spirv-opt')      # glslang-tools depends on spirv-tools
SPIRV_DIS = shutil.which('spirv-dis')


def corpus_file(name):
    return os.path.join(CORPUS, name)


def corpus_shaders():
    """Stage files of the corpus, except the deliberately broken ones."""
    return sorted(f for f in os.listdir(CORPUS)
                  if f.rsplit('.', 1)[-1] in STAGES and not f.startswith('bad_'))


def run_tool(*args, cwd=None):
    return subprocess.run([sys.executable, TOOL] + list(args), capture_output=True,
                          text=True, cwd=cwd or ROOT)


def compile_glsl(text, stage, spirv=False):
    """(ok, log, disassembly) of glslangValidator on `text` as a `stage` shader."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'shader.' + stage)
        with open(path, 'w') as f:
            f.write(text)
        cmd = [GLSLANG, '-S', stage]
        if spirv:
            cmd += ['-G', '--aml', '--amb', '-H', '-o', os.path.join(d, 'out.spv')]
        p = subprocess.run(cmd + [path], capture_output=True, text=True)
        return p.returncode == 0, p.stdout + p.stderr, p.stdout


def optimized_spirv(text, stage):
    """(ok, log, disassembly) of the shader compiled to SPIR-V and run through `spirv-opt -O`:
    functions inlined, locals promoted to SSA, constants folded, dead code removed. Two shaders
    that compute the same thing (one with a local inlined, a constant folded or a dead function
    removed) give the same optimized module up to ids and names; a rewrite that changed what is
    computed would change it."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'shader.' + stage)
        with open(path, 'w') as f:
            f.write(text)
        spv = os.path.join(d, 'out.spv')
        p = subprocess.run([GLSLANG, '-S', stage, '-G', '--aml', '--amb', '-o', spv, path],
                           capture_output=True, text=True)
        if p.returncode:
            return False, p.stdout + p.stderr, ''
        opt = os.path.join(d, 'opt.spv')
        p = subprocess.run([SPIRV_OPT, '-O', spv, '-o', opt], capture_output=True, text=True)
        if p.returncode:
            return False, p.stdout + p.stderr, ''
        p = subprocess.run([SPIRV_DIS, '--raw-id', opt], capture_output=True, text=True)
        return p.returncode == 0, p.stderr, p.stdout


def spirv_dis_profile(disassembly):
    """Multiset of the instructions of a spirv-dis listing, ids replaced by their defining
    opcode (so that names and numbering do not matter) and debug instructions dropped."""
    defs = {}
    lines = []
    for line in disassembly.splitlines():
        line = line.strip()
        if not line or line.startswith(';'):
            continue
        m = re.match(r'(%\d+) = (Op\w+)(.*)', line)
        if m:
            res, op, rest = m.groups()
            defs[res] = op
        else:
            m = re.match(r'(Op\w+)(.*)', line)
            op, rest = m.groups()
        if op in ('OpName', 'OpMemberName', 'OpSource', 'OpSourceExtension', 'OpString',
                  'OpLine', 'OpNoLine', 'OpModuleProcessed', 'OpSourceContinued'):
            continue
        lines.append((op, rest))
    c = collections.Counter()
    for op, rest in lines:
        # an operand id stands for what defines it (its opcode), literals stay as they are
        rest = re.sub(r'%\d+', lambda m: defs.get(m.group(0), '%'), rest)
        c[op + rest] += 1
    return c


_DEBUG_OPS = {'Name', 'MemberName', 'Source', 'Line', 'String', 'ModuleProcessed',
              'SourceExtension'}


def spirv_profile(disassembly):
    """Multiset of SPIR-V instructions (debug names dropped) plus the values
    of all constants: equal for two shaders that differ only by names,
    spelling of literals and redundant parentheses."""
    c = collections.Counter()
    for line in disassembly.splitlines()[1:]:
        if line.startswith('//') or not line.strip():
            continue
        m = re.match(r'\s*(?:\d+(?:\([^)]*\))?:)?\s*(?:\d+\(([^)]*)\)\s+)?([A-Z][A-Za-z0-9]*)(.*)',
                     line)
        if not m or m.group(2) in _DEBUG_OPS:
            continue
        op = m.group(2)
        if op in ('Constant', 'SpecConstant'):     # scalar: compare the value
            rest = re.sub(r'\d+\(', '(', m.group(3)).strip()
            op = '%s %s %s' % (op, m.group(1), rest)
        c[op] += 1
    return c
