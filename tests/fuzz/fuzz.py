#!/usr/bin/python3
"""The toolchain's fuzz suite (issue 16): generated bad input for the packer, the minifier, the
runner and tools/package, and what each must do with it.

    fuzz.py TARGET --build BUILD [--seed S] [--cases N] [--case K] [--timeout T] [--keep DIR] [-v]

TARGET is pack, glslmin, runner or package (selftest: stand-in tools broken in each way the
rules forbid must each be caught, and well-behaved ones must pass). Case K of seed S is always the same input (each
case draws from its own random.Random("S:TARGET:K")), so a failure is reproduced with
`fuzz.py TARGET --build BUILD --seed S --case K --keep DIR` (DIR keeps the case's folder).
--cases N runs cases 0..N-1 (the defaults, below, fit the stated time in tools/test; raise N to
run longer by hand). Table rows (fixed bad command lines) come first, then generated mutants.

Every case runs the tool in a fresh folder holding all of its inputs, with a time limit and a
memory limit. It passes when the tool
  - exits 0 with valid output (pack: a PE32 that pefile reads without warnings; glslmin: GLSL
    that glslangValidator accepts whenever it accepts the input, a header that g++ compiles;
    runner: the documented files; package: the documented package), or
  - exits with its documented refusal code (pack 1, glslmin 1 or 2 for a bad command line,
    runner 2, or 1 for a failure it names, package 2, or 1 for a failed step) with a one-line
    message that names what is wrong and where (glslmin FILE:LINE:COL: message; pack: IN:
    reason; intro-headless: ...; package: ...),
and never: dies by a signal, prints a traceback, runs past the time limit, leaves a partial
output or temporary file, replaces a symlink, FIFO or device it was pointed at, or changes a
file it was not asked to write. Exit status: 0 when every case passed, 1 otherwise."""
import argparse
import hashlib
import math
import os
import random
import re
import resource
import shutil
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fuzz_glsl  # noqa: E402
import fuzz_pe  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)

SOURCE = os.path.dirname(os.path.dirname(HERE))
DEFAULT_SEED = 16
# Cases per target in tools/test: sized so that the four targets together take under two
# minutes on the project's 2-core machine (measured: README, "Fuzz suite").
DEFAULT_CASES = {"pack": 70, "glslmin": 70, "runner": 58, "package": 40}
DEFAULT_TIMEOUT = {"pack": 8, "glslmin": 6, "runner": 30, "package": 30}
MEMORY_LIMIT = {"pack": 4 << 30, "glslmin": 2 << 30, "runner": None, "package": None}


# ---- running one case -----------------------------------------------------------------------

class Result:
    def __init__(self, code, stdout, stderr, seconds, timed_out):
        self.code, self.stdout, self.stderr = code, stdout, stderr
        self.seconds, self.timed_out = seconds, timed_out

    def lines(self):
        # split("\n"), not splitlines(): a U+2028 in a message is no new line on a terminal
        return [l.rstrip("\r") for l in self.stderr.split("\n") if l.strip()]


def execute(argv, cwd, timeout, memory=None, env=None, umask=0o022, stdin=None, file_size=None):
    """Runs argv in its own session (a hang is killed with all its children). `file_size`
    limits the bytes a file may get, as a full disk would (a write then fails with EFBIG)."""
    def limits():
        os.umask(umask)
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if memory:
            resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        if file_size:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a failed write, not a death
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
    start = time.time()
    process = subprocess.Popen(argv, cwd=cwd, env=env, stdin=stdin or subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               preexec_fn=limits, start_new_session=True)
    try:
        out, err = process.communicate(timeout=timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        timed_out = True
    decode = lambda b: b.decode("utf-8", "replace")  # noqa: E731
    return Result(process.returncode, decode(out), decode(err), time.time() - start, timed_out)


def snapshot(root):
    """{relative path: (kind, mode, content digest or link target)} of everything under root,
    symlinks not followed: what the case's run may change only where it was asked to write."""
    state = {}
    for parent, dirs, files in os.walk(root):
        for name in dirs + files:
            path = os.path.join(parent, name)
            rel = os.path.relpath(path, root)
            st = os.lstat(path)
            mode = stat.S_IMODE(st.st_mode)
            if stat.S_ISLNK(st.st_mode):
                state[rel] = ("symlink", 0, os.readlink(path))
            elif stat.S_ISREG(st.st_mode):
                with open(path, "rb") as f:
                    state[rel] = ("file", mode, hashlib.sha256(f.read()).hexdigest())
            elif stat.S_ISDIR(st.st_mode):
                state[rel] = ("folder", mode, "")
            elif stat.S_ISFIFO(st.st_mode):
                state[rel] = ("FIFO", mode, "")
            elif stat.S_ISCHR(st.st_mode):
                state[rel] = ("device", mode, str(st.st_rdev))
            else:
                state[rel] = ("other", mode, "")
    return state


def changes(before, after):
    """{path: what happened} between two snapshots."""
    out = {}
    for path in sorted(set(before) | set(after)):
        a, b = before.get(path), after.get(path)
        if a == b:
            continue
        if a is None:
            out[path] = "created (%s)" % b[0]
        elif b is None:
            out[path] = "removed (was a %s)" % a[0]
        elif a[0] != b[0]:
            out[path] = "%s replaced by a %s" % (a[0], b[0])
        elif a[1] != b[1]:
            out[path] = "mode %o -> %o" % (a[1], b[1])
        else:
            out[path] = "%s changed" % a[0]
    return out


class Case:
    """One input: the command, the files it needs, what it may write, how to judge success."""

    def __init__(self, label, argv, files=None, outputs=(), refusal=(1,), message=None,
                 validate=None, expect=None, env=None, setup=None, umask=0o022, output_mode=None,
                 memory=None, usage_block=False, file_size=None):
        self.label = label
        self.argv = argv                # {dir} is the case's folder
        self.files = files or {}        # name -> bytes (written before the run)
        self.outputs = set(outputs)     # paths (relative) the tool may write on success
        self.refusal = refusal          # exit codes that mean "refused, with a message"
        self.message = message          # regex the one-line refusal must match ({dir} filled)
        self.validate = validate        # fn(folder, result) -> list of problems, on exit 0
        self.expect = expect            # None, or the exit code this row must give
        self.env = env
        self.setup = setup              # fn(folder): FIFOs, symlinks, devices ...
        self.umask = umask
        self.output_mode = output_mode  # mode a new output file must have on success
        self.memory = memory            # address space limit, bytes (default: the target's)
        self.usage_block = usage_block  # exit 2 may print the usage lines before its message
        self.file_size = file_size      # RLIMIT_FSIZE: a disk that fills up


def judge(case, folder, result, before, after):
    problems = []
    if result.timed_out:
        problems.append("hang: still running after the time limit (killed)")
    elif result.code < 0:
        problems.append("killed by %s" % signal.Signals(-result.code).name)
    if "Traceback (most recent call last)" in result.stderr:
        problems.append("traceback: %s" % (result.lines()[-1:] or [""])[0][:160])
    if problems:
        pass
    elif case.expect is not None and result.code != case.expect:
        problems.append("exit %d, want %d" % (result.code, case.expect))
    elif result.code == 0:
        if case.validate:
            problems += case.validate(folder, result)
    elif result.code in case.refusal:
        lines = result.lines()
        if case.usage_block and result.code == 2 and lines and lines[0].startswith("usage:"):
            lines = [l for l in lines if not l.startswith(("usage:", " "))]
        if len(lines) != 1:
            problems.append("refusal (exit %d) with %d lines of message, want 1: %r"
                            % (result.code, len(lines), result.stderr[-300:]))
        elif case.message and not re.match(case.message.replace("{dir}", re.escape(folder)), lines[0]):
            problems.append("message does not say what and where: %r" % lines[0][:200])
        elif not lines[0].isprintable():
            problems.append("message holds unprintable characters: %r" % lines[0][:200])
    else:
        problems.append("exit %d is not documented (0 or %s): %r" % (
            result.code, " or ".join(map(str, case.refusal)), (result.lines()[-1:] or [""])[0][:160]))
    for path, what in changes(before, after).items():
        if path not in case.outputs:
            problems.append("%s: %s, which the tool was not asked to write" % (path, what))
        elif result.code != 0:
            problems.append("%s: %s by a run that did not succeed (partial output)" % (path, what))
        elif "replaced by" in what:
            problems.append("%s: %s (want it written through, or a refusal)" % (path, what))
    if result.code == 0 and case.output_mode is not None:
        for path in case.outputs:
            full = os.path.join(folder, path)
            if os.path.isfile(full) and not os.path.islink(full) and path not in before:
                mode = stat.S_IMODE(os.stat(full).st_mode)
                if mode != case.output_mode:
                    problems.append("%s: mode %03o, want %03o (umask %03o)" % (path, mode, case.output_mode, case.umask))
    return problems


def run_case(target, case, timeout, keep=None):
    folder = tempfile.mkdtemp(prefix="fuzz-%s-" % target)
    try:
        for name, data in case.files.items():
            path = os.path.join(folder, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        readers = case.setup(folder) if case.setup else []
        before = snapshot(folder)
        argv = [a.replace("{dir}", folder) for a in case.argv]
        env = dict(os.environ, **(case.env or {}))
        memory = case.memory if case.memory is not None else MEMORY_LIMIT[target]
        result = execute(argv, folder, timeout, memory, env, case.umask, file_size=case.file_size)
        for reader in readers or []:
            release_fifo(reader.path)
            reader.join(5)
        after = snapshot(folder)
        return result, judge(case, folder, result, before, after)
    finally:
        if keep:
            if os.path.exists(keep):
                shutil.rmtree(keep)
            shutil.copytree(folder, keep, symlinks=True)
        shutil.rmtree(folder, ignore_errors=True)


def fifo_reader(path):
    """A FIFO at `path` with a reader, so that a tool writing through it does not block."""
    os.mkfifo(path)

    def drain():
        try:
            fd = os.open(path, os.O_RDONLY)
            while os.read(fd, 1 << 16):
                pass
            os.close(fd)
        except OSError:
            pass
    reader = threading.Thread(target=drain, daemon=True)
    reader.path = path
    reader.start()
    return reader


def release_fifo(path):
    """Unblocks a reader that no writer came to."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_NONBLOCK)
        os.close(fd)
    except OSError:
        pass


def device_node(path):
    """A character device like /dev/null, private to the case: a tool that renames over its
    output replaces this node, not the machine's /dev/null. Needs root; else a symlink to
    /dev/null (the tool then has to follow it to the device). The node is Linux's null device
    by number (1, 3), not /dev/null's: on the shared machine /dev/null itself has been found a
    regular file, left by some tool that renamed over it."""
    if os.geteuid() == 0:
        os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    else:
        os.symlink("/dev/null", path)


# Output destinations every tool must treat alike: (label, setup(folder, name) -> readers).
def dest_symlink(folder, name):
    with open(os.path.join(folder, "real-" + name), "wb") as f:
        f.write(b"old contents")
    os.symlink("real-" + name, os.path.join(folder, name))
    return []


def dest_fifo(folder, name):
    return [fifo_reader(os.path.join(folder, name))]


def dest_device(folder, name):
    device_node(os.path.join(folder, name))
    return []


def dest_existing(folder, name):
    with open(os.path.join(folder, name), "wb") as f:
        f.write(b"old contents")
    return []


DESTINATIONS = [("a symlink to a file", dest_symlink), ("a FIFO with a reader", dest_fifo),
                ("a character device", dest_device), ("an existing file", dest_existing)]


# ---- pack -----------------------------------------------------------------------------------

def pe_problems(path):
    """Why `path` is not a well-formed PE32, or []."""
    try:
        import pefile
    except ImportError:
        return ["pefile is missing (tools/lib/deps.sh installs python3-pefile)"]
    try:
        pe = pefile.PE(path)
    except Exception as error:  # pefile raises PEFormatError and others on a broken file
        return ["output is not a PE: %s" % error]
    # The packer compresses resources into its stream (tools/pack/pe.cpp: "work once the exe
    # runs"): the resource directory's RVA lies in memory stage 2 fills, not in the file, so
    # pefile cannot read it there. Whether the packed resources work is pack_wine's question.
    resource_rva = pe.OPTIONAL_HEADER.DATA_DIRECTORY[2].VirtualAddress if len(
        pe.OPTIONAL_HEADER.DATA_DIRECTORY) > 2 else 0
    in_file = False
    if resource_rva:
        try:
            offset = pe.get_offset_from_rva(resource_rva)
            in_file = offset is not None and offset + 16 <= os.path.getsize(path)
        except Exception:  # pefile raises on an RVA outside every section
            in_file = False
    warnings = [w for w in pe.get_warnings() if in_file or not (
        "IMAGE_RESOURCE_DIRECTORY" in w or "resources directory" in w)]
    problems = ["pefile: %s" % w for w in warnings[:3]]
    if pe.FILE_HEADER.Machine != 0x14C or pe.OPTIONAL_HEADER.Magic != 0x10B:
        problems.append("output is not PE32 i386")
    return problems


def same_headline(pack, data, folder, result):
    """The figures pack prints must be those of a run that did not overwrite its input (they
    describe the input, not what replaced it): the headline without its path and timings."""
    def figures(text):
        for line in text.splitlines():
            m = re.match(r"pack: .*?: (packed .*?)(; pack [\d.]+s, depack [\d.]+s)?$", line)
            if m:
                return m.group(1)
        return None
    copy = os.path.join(folder, ".headline-in.exe")
    with open(copy, "wb") as f:
        f.write(data)
    try:
        normal = execute([pack, copy, "-o", copy + ".out", "--fast"], folder, 30)
    finally:
        for path in (copy, copy + ".out"):
            if os.path.exists(path):
                os.unlink(path)
    got, want = figures(result.stdout + result.stderr), figures(normal.stdout + normal.stderr)
    if got is None or want is None:
        return ["no headline 'pack: OUT: packed ...' to compare (got %r)" % (result.stdout + result.stderr)[:120]]
    if got != want:
        return ["headline says %r; for this input it is %r" % (got[:120], want[:120])]
    return []


def pack_cases(build, seed, count):
    pack = os.path.join(build, "pack")
    inputs = {name: open(os.path.join(build, path), "rb").read() for name, path in (
        ("intro-unpacked.exe", "intro-unpacked.exe"), ("intro-test-unpacked.exe", "intro-test-unpacked.exe"),
        ("fixture.exe", "pack_fixtures/fixture.exe"), ("fixture_big.exe", "pack_fixtures/fixture_big.exe"),
        ("fixture_res.exe", "pack_fixtures/fixture_res.exe"))}
    fixture = inputs["fixture.exe"]
    refused = r"pack: %s: \S.*$"

    def valid(out, data=None, report=None):
        def check(folder, result):
            problems = dropped_imports(folder, data, report)
            path = os.path.join(folder, out)
            if not os.path.exists(path):
                return ["exit 0 but no %s" % out]
            mode = os.stat(path).st_mode
            if stat.S_ISFIFO(mode) or stat.S_ISCHR(mode):
                return []  # written through: nothing to read back
            past = fuzz_pe.raw_data_past_end(data) if data else []
            if past:  # what it packed in place of the missing bytes came from somewhere else
                return ["packed an input whose section %s has raw data past the end of the file" % past[0]]
            return problems + pe_problems(path)
        return check

    def dropped_imports(folder, data, report):
        """The report's DLL count must be what the loader would import from the input."""
        if not (data and report and os.path.isfile(os.path.join(folder, report))):
            return []
        want = fuzz_pe.import_dlls(data)
        with open(os.path.join(folder, report), errors="replace") as f:
            m = re.search(r"import names .*?(\d+) DLLs?\)", f.read())
        if not m:  # (the check would pass by saying nothing)
            return ["the report has no line 'import names ... (N DLLs)'"]
        if want is None or int(m.group(1)) == want:
            return []
        return ["the packed exe imports %s DLLs; the input's import table lists %d" % (m.group(1), want)]

    table = [
        Case("--search abc (not a number)", [pack, "in.exe", "-o", "out.exe", "--search", "abc"],
             {"in.exe": fixture}, ["out.exe"], message=r"pack: .*(search|abc).*$", expect=1),
        Case("--search -1", [pack, "in.exe", "-o", "out.exe", "--search", "-1"],
             {"in.exe": fixture}, ["out.exe"], message=r"pack: .*search.*$", expect=1),
        Case("--search nan", [pack, "in.exe", "-o", "out.exe", "--search", "nan"],
             {"in.exe": fixture}, ["out.exe"], message=r"pack: .*search.*$", expect=1),
        Case("a full disk: the previous exe stays whole", [pack, "in.exe", "-o", "out.exe", "--fast"],
             {"in.exe": fixture, "out.exe": b"a previous good output"}, ["out.exe"], message=r"pack: .*out\.exe.*$",
             expect=1, file_size=4096),
        Case("--model-only on a folder", [pack, "--model-only", "{dir}/sub"], {"sub/keep": b"x"},
             message=refused % r"\S*sub", expect=1),
        Case("--model-only on a missing file", [pack, "--model-only", "missing.bin"], message=refused % "missing.bin",
             expect=1),
        Case("input is a folder", [pack, "sub", "-o", "out.exe"], {"sub/keep": b"x"}, ["out.exe"],
             message=refused % "sub", expect=1),
        Case("input missing", [pack, "missing.exe", "-o", "out.exe"], outputs=["out.exe"], message=refused % "missing.exe",
             expect=1),
        Case("empty input", [pack, "in.exe", "-o", "out.exe"], {"in.exe": b""}, ["out.exe"], message=refused % "in.exe",
             expect=1),
        Case("-o into a missing folder", [pack, "in.exe", "-o", "no/such/out.exe", "--fast"], {"in.exe": fixture},
             message=r"pack: .*no/such/out\.exe.*$"),
        Case("-o a folder", [pack, "in.exe", "-o", "sub", "--fast"], {"in.exe": fixture, "sub/keep": b"x"},
             message=r"pack: .*sub.*$"),
        Case("--report into a missing folder: no exe written either",
             [pack, "in.exe", "-o", "out.exe", "--report", "no/such/r.txt", "--fast"], {"in.exe": fixture},
             ["out.exe"], message=r"pack: .*no/such/r\.txt.*$", expect=1),
        Case("--map that does not exist: no exe written",
             [pack, "in.exe", "-o", "out.exe", "--map", "missing.map", "--fast"], {"in.exe": fixture},
             ["out.exe"], message=r"pack: .*missing\.map.*$", expect=1),
        Case("--map that is not a map", [pack, "in.exe", "-o", "out.exe", "--map", "in.exe", "--fast"],
             {"in.exe": fixture}, ["out.exe"], message=r"pack: .*$", validate=valid("out.exe")),
        Case("-o equal to the input: the headline describes the input", [pack, "in.exe", "-o", "in.exe", "--fast"],
             {"in.exe": fixture}, ["in.exe"], validate=lambda folder, result: valid("in.exe")(folder, result)
             + same_headline(pack, fixture, folder, result)),
        Case("a new -o gets the umask's mode", [pack, "in.exe", "-o", "out.exe", "--fast"], {"in.exe": fixture},
             ["out.exe"], validate=valid("out.exe"), umask=0o027, output_mode=0o640, expect=0),
    ]
    # The layout arithmetic at its edge (issue 16.2): align(x, 0xFFFFF000) wraps to 0 and the
    # check that the last section's data lies inside the file passes.
    for name in ("fixture.exe", "intro-unpacked.exe"):
        pe = fuzz_pe.Pe(inputs[name])
        last = pe.section(pe.sections_count - 1)
        for alignment in (0xFFFFF000, 0xFFFFFFFF):
            data = fuzz_pe.put(inputs[name], pe.opt + 36, 4, alignment)
            data = fuzz_pe.put(data, last["header"] + 16, 4, len(data) - last["raw"] + 0x7000)
            data = fuzz_pe.put(data, last["header"] + 8, 4, pe.u32(pe.opt + 56) - last["rva"])
            table.append(Case("%s: FileAlignment 0x%X, the last section's data past the end of the file"
                              % (name, alignment), [pack, "in.exe", "-o", "out.exe", "--fast"], {"in.exe": data},
                              ["out.exe"], message=refused % "in.exe", validate=valid("out.exe", data)))
    # A refusal that names a section whose name is control characters must still be one
    # printable line (the first section, moved off its page so that it is refused).
    pe = fuzz_pe.Pe(fixture)
    first = pe.section(0)["header"]
    data = bytearray(fixture)
    data[first:first + 8] = b"\n\x1b[2J\r\x07\x00"
    data = fuzz_pe.put(bytes(data), first + 12, 4, pe.section(0)["rva"] + 1)
    table.append(Case("fixture.exe: a refused section named with control characters",
                      [pack, "in.exe", "-o", "out.exe", "--fast"], {"in.exe": data}, ["out.exe"],
                      message=refused % "in.exe", expect=1))
    # An import directory whose Size is 0 (the loader walks the descriptors anyway).
    pe = fuzz_pe.Pe(fixture)
    data = fuzz_pe.put(fixture, pe.dirs + 12, 4, 0)
    table.append(Case("fixture.exe: Import directory Size 0", [pack, "in.exe", "-o", "out.exe", "--fast", "--report",
                                                               "r.txt"], {"in.exe": data}, ["out.exe", "r.txt"],
                      message=refused % "in.exe", validate=valid("out.exe", data, "r.txt")))
    last = pe.section(pe.sections_count - 1)
    data = fuzz_pe.put(fuzz_pe.put(fixture, pe.opt + 36, 4, 0xFFFFFFFF), last["header"] + 20, 4, 0x10000000)
    table.append(Case("fixture.exe: FileAlignment 0xFFFFFFFF, the last section's data 256 MB past the end",
                      [pack, "in.exe", "-o", "out.exe", "--fast"], {"in.exe": data}, ["out.exe"],
                      message=refused % "in.exe", validate=valid("out.exe", data)))
    for label, setup in DESTINATIONS:
        table.append(Case("-o is %s" % label, [pack, "in.exe", "-o", "out.exe", "--fast"], {"in.exe": fixture},
                          ["out.exe", "real-out.exe"], message=r"pack: .*out\.exe.*$", validate=valid("out.exe"),
                          setup=lambda folder, s=setup: s(folder, "out.exe")))
    for k in range(count):
        if k < len(table):
            yield k, table[k]
            continue
        rng = random.Random("%d:pack:%d" % (seed, k))
        # Byte flips on the small fixtures (a full pack is fast); structure on every input.
        # (the fixtures pack fastest; fixture_res.exe has a resource tree, which the packer
        # walks to move its data entries)
        name = rng.choices(list(inputs), weights=[1, 1, 3, 2, 2])[0]
        label, data = fuzz_pe.mutate(inputs[name], rng)
        argv = [pack, "in.exe", "-o", "out.exe", "--fast"]
        outputs = ["out.exe"]
        if rng.random() < 0.3:
            argv += ["--report", "report.txt"]
            outputs.append("report.txt")
        files = {"in.exe": data}
        if rng.random() < 0.3:
            files["out.exe"] = b"a previous good output"
        yield k, Case("%s: %s" % (name, label), argv, files, outputs, message=refused % "in.exe",
                      validate=valid("out.exe", data, "report.txt" if "report.txt" in outputs else None))


# ---- glslmin --------------------------------------------------------------------------------

GLSLANG = shutil.which("glslangValidator") or "glslangValidator"
STAGES = (".vert", ".frag", ".comp", ".geom", ".tesc", ".tese")


def glslang_accepts(path, stage, folder):
    r = execute([GLSLANG, "-S", stage, path], folder, 30)
    return r.code == 0


def glslmin_cases(build, seed, count):
    tool = os.path.join(SOURCE, "tools", "glslmin")
    shader_dir = os.path.join(SOURCE, "shaders")
    sources = {}
    for name in sorted(os.listdir(shader_dir)):
        if name.endswith(STAGES + (".glsl",)):
            with open(os.path.join(shader_dir, name), "rb") as f:
                sources[name] = f.read()
    # The look's shaders include the switches from "../src/config.h". A case's folder is flat,
    # so the harness puts config.h beside the shaders and points those includes at it.
    with open(os.path.join(SOURCE, "src", "config.h"), "rb") as f:
        sources["config.h"] = f.read()
    for name in list(sources):
        sources[name] = sources[name].replace(b'"../src/config.h"', b'"config.h"')
    stages = [n for n in sources if n.endswith(STAGES)]
    located = r"(?P<file>[^:]+):(?P<line>[1-9]\d*):(?P<col>[1-9]\d*): \S.*$"

    def valid_text(stage_file, out):
        """Exit 0: the output compiles whenever the input (includes inlined) does."""
        def check(folder, result):
            text = result.stdout if out is None else open(os.path.join(folder, out), "rb").read().decode(
                "utf-8", "replace")
            if not stage_file.endswith(STAGES):
                return []
            stage = stage_file.rsplit(".", 1)[1]
            original = os.path.join(folder, ".input-inlined." + stage)
            with open(original, "w", encoding="utf-8", errors="surrogateescape") as f:
                f.write(fuzz_glsl.inline_includes(os.path.join(folder, stage_file)))
            minified = os.path.join(folder, ".output." + stage)
            with open(minified, "w") as f:
                f.write(text)
            try:  # (the output first: it mostly compiles, and then the input need not be checked)
                if not glslang_accepts(minified, stage, folder) and glslang_accepts(original, stage, folder):
                    return ["the input compiles (glslangValidator) but the output does not"]
                return []
            finally:
                os.unlink(original)
                os.unlink(minified)
        return check

    def valid_header(out):
        def check(folder, result):
            # Included from a .cpp, as the build uses it (a header compiled alone warns about
            # its #pragma once).
            with open(os.path.join(folder, ".use-header.cpp"), "w") as f:
                f.write('#include "%s"\n' % out)
            try:
                r = execute(["g++", "-std=c++17", "-fsyntax-only", ".use-header.cpp"], folder, 60)
            finally:
                os.unlink(os.path.join(folder, ".use-header.cpp"))
            errors = [l for l in r.lines() if "error" in l] or r.lines()
            return [] if r.code == 0 else ["the header does not compile: %s" % (errors[:1] or [""])[0][:200]]
        return check

    def files_with(extra=None):
        files = dict(sources)
        files.update(extra or {})
        return files

    def up(text):
        """The stage moved one folder down: its includes one folder up."""
        return text.replace(b'"layout.glsl"', b'"../layout.glsl"').replace(b'"config.h"', b'"../config.h"')

    frag = "post.frag"
    table = [
        Case("non-UTF-8 byte in a stage", [tool, "bad.frag"], files_with({"bad.frag": sources[frag][:40] + b"\xff\xfe" + sources[frag][40:]}),
             message=located),
        Case("non-UTF-8 byte through #include", [tool, frag], files_with({"layout.glsl": b"\xc3\x28" + sources["layout.glsl"]}),
             message=located),
        Case("non-ASCII identifier (lexer)", [tool, "u.frag"], files_with({"u.frag": b"#version 460\nout float \xc3\xb6;\nvoid main(){}\n"}),
             message=located),
        Case("o = 09 (rewrite)", [tool, "n.frag"], files_with({"n.frag": b"#version 460\nout int o;\nvoid main(){ o = 09; }\n"}),
             message=located),
        Case("1e999999999 (decimal overflow)", [tool, "e.frag"], files_with({"e.frag": b"#version 460\nout float o;\nvoid main(){ o = 1e999999999; }\n"}),
             message=located),
        Case("#if 1 << -1", [tool, "s.frag"], files_with({"s.frag": b"#version 460\n#if 1 << -1\n#endif\nvoid main(){}\n"}),
             message=located),
        Case("exponential macro expansion", [tool, "x.frag"], files_with({"x.frag": ("#version 460\n#define X0 a\n" + "".join(
            "#define X%d X%d X%d\n" % (i, i - 1, i - 1) for i in range(1, 40)) + "out float o;\nvoid main(){ float a = 1.; o = X39; }\n").encode()}),
            message=located),
        Case('#include "/dev/zero"', [tool, "z.frag"], files_with({"z.frag": b'#version 460\n#include "/dev/zero"\nvoid main(){}\n'}),
             message=located),
        # Linear work is well under a second; the quadratic single-use inlining took 19 s of CPU.
        Case("4000 locals, each used by the next (time)", [tool, "l.frag"], files_with({"l.frag": (
            "#version 460\nout float o;\nvoid main(){float v0 = 1.0;" + "".join(
                "float v%d = v%d + 1.0;" % (n, n - 1) for n in range(1, 4000)) + "o = v3999;}\n").encode()}),
            message=located),
        Case("header: a file name with a space", [tool, "--format", "header", "-o", "s.h", "my shader.frag"],
             files_with({"my shader.frag": sources[frag]}), ["s.h"], message=r"(glslmin: |.*:\d+:\d+: ).*$",
             validate=valid_header("s.h"), refusal=(1, 2), usage_block=True),
        Case("header: a non-ASCII file name", [tool, "--format", "header", "-o", "s.h", "\u00fcber.frag"],
             files_with({"\u00fcber.frag": sources[frag]}), ["s.h"], message=r"(glslmin: |.*:\d+:\d+: ).*$",
             validate=valid_header("s.h"), refusal=(1, 2), usage_block=True),
        Case("header: two files of one name in two folders", [tool, "--format", "header", "-o", "s.h", "a/x.frag", "b/x.frag"],
             files_with({"a/x.frag": up(sources[frag]), "b/x.frag": up(sources[frag])}),
             ["s.h"], message=r"(glslmin: |.*:\d+:\d+: ).*$", validate=valid_header("s.h"), refusal=(1, 2),
             usage_block=True),
        Case("a new -o gets the umask's mode", [tool, "-o", "out.frag", frag], files_with(), ["out.frag"],
             validate=valid_text(frag, "out.frag"), umask=0o022, output_mode=0o644, expect=0),
    ]
    for label, setup in DESTINATIONS:
        table.append(Case("-o is %s" % label, [tool, "-o", "out.frag", frag], files_with(), ["out.frag", "real-out.frag"],
                          message=r"glslmin: .*out\.frag.*$",
                          validate=lambda folder, result: [],
                          setup=lambda folder, s=setup: s(folder, "out.frag")))
    for k in range(count):
        if k < len(table):
            yield k, table[k]
            continue
        rng = random.Random("%d:glslmin:%d" % (seed, k))
        stage = rng.choice(stages)
        files = dict(sources)
        # Mostly the stage itself; sometimes a snippet it includes (errors through #include).
        includes = [n for n in sources if n.endswith(".glsl") and ('"%s"' % n).encode() in sources[stage]]
        victim = rng.choice(includes) if includes and rng.random() < 0.2 else stage
        label, text = fuzz_glsl.mutate(sources[victim].decode("utf-8"), rng, victim)
        files[victim] = text.encode("utf-8", "surrogateescape")
        mode = rng.choices(["text", "text -o", "readable", "header"], weights=[5, 3, 2, 1])[0]
        if mode == "header":
            other = rng.choice(stages)
            argv = [tool, "--format", "header", "-o", "s.h", stage] + ([other] if other != stage else [])
            yield k, Case("%s: %s (header)" % (victim, label), argv, files, ["s.h"], message=located,
                          validate=valid_header("s.h"))
            continue
        argv = [tool] + (["--readable"] if mode == "readable" else [])
        outputs = []
        if mode == "text -o":
            argv += ["-o", "out" + os.path.splitext(stage)[1]]
            outputs = [argv[-1]]
            if rng.random() < 0.5:
                files[argv[-1]] = b"// a previous good output\n"
        argv.append(stage)
        yield k, Case("%s: %s (%s)" % (victim, label, mode), argv, files, outputs, message=located,
                      validate=valid_text(stage, outputs[0] if outputs else None))


# ---- the runner ------------------------------------------------------------------------------

def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def runner_cases(build, seed, count):
    runner = os.path.join(build, "intro-headless")
    usage = r"intro-headless: \S.*$"
    shots = "shots"

    def rendered(size, names):
        def check(folder, result):
            found = sorted(os.listdir(os.path.join(folder, shots)))
            problems = [] if found == sorted(names) else ["wrote %s, want %s" % (found, sorted(names))]
            for name in found:
                got = png_size(os.path.join(folder, shots, name))
                if got != size:
                    problems.append("%s is %s, want a %dx%d PNG" % (name, got, size[0], size[1]))
            return problems
        return check

    def render(*extra):
        return [runner, "render", "--out", shots] + list(extra)

    rows = [
        ([runner, "frobnicate"], "unknown command"), ([runner, "render", "--help"], "unknown option"),
        (render("--size", "64x36"), "no --time"), (render("--time", "1"), "no --size"),
        ([runner, "render", "--size", "64x36", "--time", "1"], "no --out"),
        (render("--size", "64x36", "--time"), "--time without a value"),
        (render("--size", "64x36", "--time", "1", "--time", "1"), "the same instant twice"),
        (render("--size", "64x36", "--time", "1", "extra"), "a stray argument"),
        (render("--size", "64x36", "--time", "1", "--backend", "vulkan"), "unknown back end"),
        (render("--size", "64x36", "--time", "1", "--scene", "../intro"), "unknown scene"),
        (render("--size", "64x36", "--time", "1", "--frames", "3"), "an option of another command"),
        ([runner, "bench", "--size", "64x36", "--frames", "1.5"], "fractional frames"),
        ([runner, "bench", "--size", "64x36", "--frames", "1e9"], "a billion frames"),
        ([runner, "dump"], "dump of nothing"), ([runner, "dump", "brdf-lut", "probe", "--out", "x"], "two dumps"),
        ([runner, "dump", "sky", "--out", "x"], "unknown dump"),
        ([runner, "dump", "brdf-lut", "--out", "no/such/lut.pfm"], "dump into a missing folder"),
        ([runner, "dump", "brdf-lut", "--out", "a-file/lut.pfm"], "dump under a file"),
        ([runner, "dump", "probe", "--out", "a-file"], "a cube dump into a file"),
        ([runner, "video", "--size", "64x36", "--fps", "30", "--out", "a-folder"], "video into a folder"),
        ([runner, "video", "--size", "65x36", "--fps", "30", "--out", "v.mp4"], "odd width"),
        ([runner, "video", "--size", "64x36", "--fps", "0.0", "--out", "v.mp4"], "fps 0"),
        ([runner, "video", "--size", "64x36", "--fps", "30", "--from", "5", "--to", "4", "--out", "v.mp4"], "from after to"),
        ([runner, "video", "--size", "64x36", "--fps", "30", "--from", "80", "--out", "v.mp4"], "an empty span"),
        ([runner, "video", "--size", "64x36", "--fps", "1e-9", "--out", "v.mp4"], "no frame at this fps"),
        (render("--size", "64x36", "--time", "1", "--out", "a-file"), "render into a file"),
    ]
    table = [Case(label, argv, {"a-file": b"keep", "a-folder/keep": b"keep"}, refusal=(2,), message=usage, expect=2)
             for argv, label in rows]
    # Destinations that are not files: written through or refused, never replaced.
    for label, setup in DESTINATIONS:
        table.append(Case("dump brdf-lut --out %s" % label, [runner, "dump", "brdf-lut", "--out", "lut.pfm"],
                          outputs=["lut.pfm", "real-lut.pfm"], refusal=(1, 2), message=usage,
                          setup=lambda folder, s=setup: s(folder, "lut.pfm")))
    table.append(Case("video --out a FIFO", [runner, "video", "--size", "64x36", "--fps", "10", "--to", "0.1", "--out", "v.mp4"],
                      refusal=(2,), message=usage, expect=2,
                      setup=lambda folder: os.mkfifo(os.path.join(folder, "v.mp4"))))
    table.append(Case("render --size 8192x8192 in 1.2 GB of memory", render("--size", "8192x8192", "--time", "1"),
                      refusal=(1,), message=r"intro-headless: out of .*memory.*$", expect=1,
                      memory=1200 << 20))

    # audio (the soundtrack as a WAV): its command line, where it writes, and song streams
    # (`--song`, what tools/songc --bin writes) that are cut or damaged. A good run prints one
    # progress line ("audio: the song ... rendered") before the WAV, so only exit 0 with the
    # WAV, or one refusal line after that progress line, passes.
    wav_bytes = 44 + round(0.05 * 44100) * 4  # --to 0.05: 2205 stereo 16-bit frames
    song = open(os.path.join(build, "gen-song", "song.bin"), "rb").read()

    def audio(*extra):
        return [runner, "audio", "--to", "0.05", "--out", "s.wav"] + list(extra)

    def wav_written(name="s.wav"):
        def check(folder, result):
            path = os.path.join(folder, name)
            if stat.S_ISFIFO(os.stat(path).st_mode) or stat.S_ISCHR(os.stat(path).st_mode):
                return []
            with open(path, "rb") as f:
                data = f.read()
            if data[:4] != b"RIFF" or data[8:12] != b"WAVE" or len(data) != wav_bytes:
                return ["%s is %d bytes starting %r, want a %d-byte WAV" % (name, len(data), data[:12], wav_bytes)]
            return []
        return check
    audio_rows = [
        ([runner, "audio", "--to", "0.05"], "audio without --out"),
        (audio("--from", "nan"), "audio --from nan"), (audio("--from", "0x10"), "audio --from 0x10"),
        ([runner, "audio", "--from", "5", "--to", "4", "--out", "s.wav"], "audio --from after --to"),
        ([runner, "audio", "--from", "80", "--out", "s.wav"], "audio of an empty span"),
        ([runner, "audio", "--to", "inf", "--out", "s.wav"], "audio --to inf"),
        ([runner, "audio", "--to", "0.05", "--out", "a-folder"], "audio into a folder"),
        ([runner, "audio", "--to", "0.05", "--out", "no/such/s.wav"], "audio into a missing folder"),
        ([runner, "audio", "--to", "0.05", "--out", "a-file/s.wav"], "audio under a file"),
        (audio("--song"), "audio --song without a value"), (audio("--size", "64x36"), "audio --size"),
    ]
    table += [Case(label, argv, {"a-file": b"keep", "a-folder/keep": b"keep"}, refusal=(2,), message=usage, expect=2)
              for argv, label in audio_rows]
    table.append(Case("audio --song a missing file", audio("--song", "missing.bin"), refusal=(1,),
                      message=r"intro-headless: .*missing\.bin.*$", expect=1))
    table.append(Case("audio --song a file that is no song", audio("--song", "a-file"), {"a-file": b"keep"},
                      refusal=(1,), message=r"intro-headless: .*a-file.*$", expect=1))
    for label, setup in DESTINATIONS:
        table.append(Case("audio --out %s" % label, audio(), outputs=["s.wav", "real-s.wav"], refusal=(1, 2),
                          message=usage, validate=wav_written(), setup=lambda folder, s=setup: s(folder, "s.wav")))

    # Generated: a good render line with one value replaced by an odd one. The runner must
    # either render the documented files or refuse with exit 2 and one line.
    odd_numbers = ["nan", "-nan", "inf", "-inf", "1e-50", "-0", "+0", "0x10", "0X1p3", " 1", "1 ", "+1", "", "1e",
                   "1e+", ".", "-.5", "1.", ".5", "\u0661", "1_0", "1,5", "12" * 30, "1e38", "1e39", "80", "80.0001",
                   "79.9999", "-1e-50", "0.0005", "0.0004999", "1" + "0" * 20, "--", "--out", "\x7f", "1\n2"]
    odd_sizes = ["64x36", "64X36", "x36", "64x", "64x36x2", "+64x36", "64x+36", "-64x36", " 64x36", "64x36 ", "64 x36",
                 "0x0", "1x1", "1x2", "2x1", "2x2", "16x9", "8192x1", "8193x9", "64x036", "0064x36", "6.4e1x36",
                 "0x40x36", "64\u00d736", "99999999999x1", "4294967360x36", "64x4294967332", "3x1"]

    def expect_time_name(text):
        """The file a render at `text` seconds must write, read as the runner documents
        (a float; -0 is 0), or None for what is not a finite number."""
        try:
            value = float(text)
        except ValueError:
            return None
        if not math.isfinite(value) or abs(value) > 3e38:
            return None
        value = struct.unpack("<f", struct.pack("<f", value))[0] + 0.0
        return "intro_egl_64x36_%.3f.png" % (0.0 if value == 0 else value)

    def letterboxed(dims, check):
        """A frame whose 16:9 box (src/render/frame_targets.cpp) is empty is all black bars."""
        w, h = dims
        box = (h * 16 // 9, h) if w * 9 > h * 16 else (w, w * 9 // 16)

        def both(folder, result):
            if box[0] <= 0 or box[1] <= 0:
                return ["rendered %dx%d, which holds no 16:9 picture" % dims]
            return check(folder, result)
        return both

    def not_a_time(folder, result):
        return ["exit 0 for a time that is not a number"]

    def not_a_size(folder, result):
        return ["exit 0 for a size that is not WxH"]

    for k in range(count):
        if k < len(table):
            yield k, table[k]
            continue
        rng = random.Random("%d:runner:%d" % (seed, k))
        if rng.random() < 0.25:
            # The song stream cut or with bytes flipped (a good render takes a few seconds:
            # a quarter of the generated cases).
            data = bytearray(song)
            if rng.random() < 0.4:
                cut = rng.randrange(len(data))
                data, label = data[:cut], "cut to %d of %d bytes" % (cut, len(song))
            else:
                where = sorted(rng.randrange(len(data)) for _ in range(rng.choice([1, 2, 4, 16])))
                for w in where:
                    data[w] ^= 1 << rng.randrange(8) if rng.random() < 0.7 else rng.randrange(1, 256)
                label = "bytes flipped at %s" % ",".join(str(w) for w in where)
            yield k, Case("audio --song: %s" % label, audio("--song", "m.bin"), {"m.bin": bytes(data)},
                          ["s.wav"], refusal=(1,), message=r"intro-headless: .*m\.bin.*$", validate=wav_written())
            continue
        if rng.random() < 0.5:
            t = rng.choice(odd_numbers)
            name = expect_time_name(t)
            yield k, Case("render --time %r" % t, render("--size", "64x36", "--time", t), refusal=(2,),
                          message=usage, outputs=[shots] + ([os.path.join(shots, name)] if name else []),
                          validate=rendered((64, 36), [name]) if name else not_a_time)
        else:
            size = rng.choice(odd_sizes)
            m = re.fullmatch(r"(\d+)[xX](\d+)", size)
            dims = (int(m.group(1)), int(m.group(2))) if m else (0, 0)
            name = "intro_egl_%dx%d_1.000.png" % dims
            yield k, Case("render --size %r" % size, render("--size", size, "--time", "1"), refusal=(2,),
                          message=usage, outputs=[shots, os.path.join(shots, name)],
                          validate=letterboxed(dims, rendered(dims, [name])) if m else not_a_size)


# ---- tools/package ----------------------------------------------------------------------------

FAKE_RUNNER = r"""#!/usr/bin/python3
# A stand-in for intro-headless (fast): info prints JSON, render writes a small PNG.
import os, sys
if sys.argv[1] == "info":
    print('{"scene": "intro", "duration": 80.0}')
elif sys.argv[1] == "render":
    out = sys.argv[sys.argv.index("--out") + 1]
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "shot.png")
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n")
    print(path)
else:
    sys.exit(2)
"""


def package_cases(build, seed, count):
    tool = os.path.join(SOURCE, "tools", "package")
    base_files = {"build/intro.exe": b"MZ packed", "build/intro-fallback.exe": b"MZ fallback",
                  "build/intro-headless": FAKE_RUNNER.encode(), "home/thesis.txt": b"years of work",
                  "a-file": b"keep me", "full/keep": b"keep"}

    def setup(folder):
        os.chmod(os.path.join(folder, "build", "intro-headless"), 0o755)
        return []

    def package(*extra):
        return [tool, "--build", "{dir}/build"] + list(extra)

    def made(out, name):
        def check(folder, result):
            want = sorted([".tools-package", name + ".exe", name + "-unpacked.exe", name + ".nfo", name + ".png"])
            got = sorted(os.listdir(os.path.join(folder, out))) if os.path.isdir(os.path.join(folder, out)) else None
            problems = [] if got == want else ["package holds %s, want %s" % (got, want)]
            if not os.path.isfile(os.path.join(folder, os.path.dirname(out), name + ".zip")):
                problems.append("no %s.zip beside the package" % name)
            return problems
        return check

    def allowed(out, name):
        parent = os.path.dirname(out)
        return [out] + [os.path.join(out, n) for n in (".tools-package", name + ".exe", name + "-unpacked.exe",
                                                        name + ".nfo", name + ".png")] + [os.path.join(parent, name + ".zip")]

    refuse = r"package: \S.*$"
    rows = [
        (package("--out", "."), "--out . (the case folder, not empty)"),
        (package("--out", "{dir}/home"), "--out ~ (not empty)"),
        (package("--out", "a-file"), "--out a file"),
        (package("--out", "a-file/compo"), "--out under a file"),
        (package("--out", "/"), "--out /"),
        (package("--out", "{dir}/build"), "--out the build folder"),
        (package("--out", "full"), "--out a folder with a file in it"),
        (package("--out", "p", "--name", "a/b"), "--name a/b"),
        (package("--out", "p", "--name", "../escaped"), "--name ../escaped"),
        (package("--out", "p", "--name", "\u00fc nicode"), "--name with non-ASCII and a space"),
        (package("--out", "p", "--name", ""), "--name empty"),
        (package("--out", "p", "--name", "x" * 300), "--name of 300 characters"),
        (package("--out", "p", "--shot-time", "nan"), "--shot-time nan"),
        (package("--out", "p", "--shot-time", "abc"), "--shot-time abc"),
        (package("--out", "p", "--video-to", "-1", "--video"), "--video-to -1"),
        (package("--out", "p", "--backend", "vulkan"), "--backend vulkan"),
        (package("--out", "p", "--frobnicate"), "unknown option"),
        ([tool, "--build", "{dir}/missing"], "--build missing"),
        ([tool, "--build", "{dir}/a-file"], "--build a file"),
        ([tool, "--build", "{dir}/home"], "--build without the exes"),
    ]
    table = [Case(label, argv, base_files, refusal=(2,), message=refuse, expect=2, setup=setup) for argv, label in rows]
    table.append(Case("a good package (fast stand-in runner)", package("--out", "p", "--name", "demo"), base_files,
                      allowed("p", "demo"), validate=made("p", "demo"), expect=0, setup=setup))
    name_alphabet = "abcXYZ019._-/\\ \u00fc\u202e\t:*?\"<>|\0~"
    for k in range(count):
        if k < len(table):
            yield k, table[k]
            continue
        rng = random.Random("%d:package:%d" % (seed, k))
        # Half the time each part is one a package can be made with (so the good path, with
        # names like "a..b" or "x.", is exercised too), else an odd one.
        alphabet = "abcXYZ019._-" if rng.random() < 0.5 else name_alphabet
        name = "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 12))).replace("\0", "")
        out = "p" if rng.random() < 0.5 else rng.choice(["home", "a-file", "deep/p", "full", "build", "p/"])
        shot = rng.choice(["10", "0", "80", "1e9", "-1"] if rng.random() < 0.5 else ["nan", "abc", "1e-9", "inf", ""])
        where = os.path.normpath(out)
        yield k, Case("--out %r --name %r --shot-time %r" % (out, name, shot),
                      package("--out", out, "--name", name, "--shot-time", shot), base_files,
                      allowed(where, name), refusal=(2,), message=refuse, validate=made(where, name), setup=setup)


# ---- the harness itself: a tool that misbehaves in each way must be caught ------------------

def selftest_cases(build, seed, count):
    """(case, whether the harness must find a problem): stand-in tools, each broken one way."""
    def sh(script):
        return ["/bin/sh", "-c", script]
    good = r"^tool: in\.txt:1:1: \S.*$"
    inputs = {"in.txt": b"input"}

    def link(folder):
        dest_symlink(folder, "out")

    rows = [
        ("writes its output", sh("echo new > out"), None, False),
        ("refuses with one line", sh("echo 'tool: in.txt:1:1: bad' >&2; exit 1"), None, False),
        ("writes through a symlink", sh("echo new > out"), link, False),
        ("dies by a signal", sh("kill -SEGV $$"), None, True),
        ("prints a traceback", [sys.executable, "-c", "raise ValueError('x')"], None, True),
        ("hangs", sh("sleep 30"), None, True),
        ("leaves a partial output", sh("echo half > out; echo 'tool: in.txt:1:1: full' >&2; exit 1"), None, True),
        ("replaces a symlink", sh("rm out; echo new > out"), link, True),
        ("changes its input", sh("echo x >> in.txt; echo new > out"), None, True),
        ("leaves a temporary file", sh("echo new > out; echo t > out.tmp"), None, True),
        ("refuses with two lines", sh("echo 'tool: in.txt:1:1: bad' >&2; echo more >&2; exit 1"), None, True),
        ("refuses without saying where", sh("echo 'something is wrong' >&2; exit 1"), None, True),
        ("refuses with unprintable bytes", sh("printf 'tool: in.txt:1:1: bad \\033[2J\\n' >&2; exit 1"), None, True),
        ("exits with an undocumented code", sh("echo 'tool: in.txt:1:1: bad' >&2; exit 3"), None, True),
        ("succeeds with bad output", sh("echo bad > out"), None, True),
    ]

    def output_is_new(folder, result):
        target = os.path.realpath(os.path.join(folder, "out"))
        return [] if open(target).read() == "new\n" else ["output is %r" % open(target).read()]
    for k, (label, argv, setup, broken) in enumerate(rows[:count]):
        case = Case(label, argv, inputs, ["out", "real-out"], message=good, validate=output_is_new, setup=setup)
        case.broken = broken
        yield k, case


# ---- main ------------------------------------------------------------------------------------

TARGETS = {"pack": pack_cases, "glslmin": glslmin_cases, "runner": runner_cases, "package": package_cases,
           "selftest": selftest_cases}
DEFAULT_CASES["selftest"] = 100
DEFAULT_TIMEOUT["selftest"] = 2
MEMORY_LIMIT["selftest"] = None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("target", choices=sorted(TARGETS))
    parser.add_argument("--build", required=True, help="the build folder (tools/build)")
    parser.add_argument("--source", help="the checkout whose tools/glslmin and tools/package to "
                        "test (default: this one)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--cases", type=int, help="run cases 0..N-1 (default: the target's default)")
    parser.add_argument("--case", type=int, action="append", help="run only case K (repeatable)")
    parser.add_argument("--timeout", type=float, help="seconds a case may take")
    parser.add_argument("--keep", help="with --case: copy the case's folder here after the run")
    parser.add_argument("-v", "--verbose", action="store_true", help="print every case")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    if args.source:
        global SOURCE
        SOURCE = os.path.abspath(args.source)
    count = args.cases if args.cases is not None else DEFAULT_CASES[args.target]
    if args.case:
        count = max(count, max(args.case) + 1)
    timeout = args.timeout or DEFAULT_TIMEOUT[args.target]
    start = time.time()
    failed = []
    ran = 0
    for k, case in TARGETS[args.target](build, args.seed, count):
        if args.case and k not in args.case:
            continue
        result, problems = run_case(args.target, case, test_time.scaled(timeout),
                                     args.keep if args.case else None)
        if args.target == "selftest":  # the verdict must be the one the stand-in deserves
            problems = ([] if bool(problems) == case.broken else
                        ["the harness %s: %s" % ("found nothing" if case.broken else "objected", problems)])
        ran += 1
        if problems:
            failed.append((k, case, problems))
        if problems or args.verbose:
            print("%s %s case %d: %s [exit %s, %.2f s]" % ("FAIL" if problems else "ok  ", args.target, k,
                                                         case.label[:150], result.code, result.seconds))
            for p in problems:
                print("       " + p)
            if problems:
                print("       again: %s %s --build %s --seed %d --case %d --keep /tmp/fuzz-case"
                      % (os.path.relpath(__file__, SOURCE), args.target, args.build, args.seed, k))
        sys.stdout.flush()
    print("fuzz %s: %d cases (seed %d), %d failed, %.1f s" % (args.target, ran, args.seed, len(failed),
                                                              time.time() - start))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
