"""Tests of build/pack: --model-only round trips, refusal of bad inputs, the
packed output (pefile without warnings, report, JSON sidecar), and packed
fixtures that must behave like the unpacked ones under 32-bit Wine.

CTest runs two groups (tests/pack/pack.cmake): pack_cli (ModelOnly, BadInputs,
PackedOutput) and pack_wine (WineFixtures, StubCorpus).
Environment: PACK_BIN (default build/pack), PACK_FIXTURES (default
build/pack_fixtures, holding fixture.exe/.map and fixture_big.exe/.map),
PACK_BUILD_DIR (the build folder whose CTest Wine fixture, build/wine, the
Wine tests use; without it they start a private Xvfb and prefix).
"""
import json
import os
import random
import re
import shutil
import stat
import struct
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PACK = os.environ.get("PACK_BIN", os.path.join(ROOT, "build", "pack"))
FIXTURES = os.environ.get("PACK_FIXTURES", os.path.join(ROOT, "build", "pack_fixtures"))
sys.path.insert(0, os.path.join(ROOT, "tests", "wine"))
import wine_fixture  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)
FIXTURE_NAMES = ["fixture", "fixture_big"]


def run_pack(*args, timeout=300):
    # (a limit for "hung": `pack --search 30` of the exe costs ~60 s idle; scaled by the load)
    return subprocess.run([PACK, *args], capture_output=True, text=True, errors="replace",
                          timeout=test_time.scaled(timeout))


def fixture(name, ext=".exe"):
    return os.path.join(FIXTURES, name + ext)


def synth_x86(n, seed):
    """Every call/jump form: E8/E9/0F8x rel32 (in and out of the image),
    rel8 jumps, indirect calls, and a truncated operand at the end."""
    rng = random.Random(seed)
    b = bytearray()
    while len(b) + 8 < n:
        k = rng.randrange(9)
        if k in (0, 1, 2):
            op = [b"\xe8", b"\xe9", bytes([0x0F, 0x80 + rng.randrange(16)])][k]
            b += op
            target = rng.randrange(n + 64) if rng.random() < 0.8 else rng.getrandbits(32)
            b += struct.pack("<I", (target - (len(b) + 4)) & 0xFFFFFFFF)
        elif k == 3:
            b += bytes([0x70 + rng.randrange(16), rng.randrange(256)])
        elif k == 4:
            b += bytes([0xEB, rng.randrange(256)])
        elif k == 5:
            b += b"\xff\x15" + struct.pack("<I", 0x402000 + 4 * rng.randrange(64))
        elif k == 6:
            b += bytes([0xFF, 0xD0 + rng.randrange(8)])
        elif k == 7:
            b += b"\x55\x89\xe5\x83\xec" + bytes([4 * rng.randrange(16)])
        else:
            b += b"\xc9\xc3"
    b += b"\xe8\x01\x02"
    return bytes(b)


class ModelOnly(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-model-")
        rng = random.Random(42)
        text = "".join(f"vec3 light{i % 17} = normalize(pos - vec3({i}.0, 1.5, -2.0));\n" for i in range(400))
        cls.corpus = {
            "empty": b"",
            "one": b"\x7f",
            "zeros": bytes(50000),
            "random": bytes(rng.getrandbits(8) for _ in range(20000)),
            "text": text.encode(),
            "x86": synth_x86(40000, 1),
        }
        pe = fixture("fixture")
        if os.path.exists(pe):
            with open(pe, "rb") as f:
                cls.corpus["pe"] = f.read()
        cls.paths = {}
        for name, data in cls.corpus.items():
            p = os.path.join(cls.tmp, name + ".bin")
            with open(p, "wb") as f:
                f.write(data)
            cls.paths[name] = p

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def roundtrip(self, name, *extra):
        r = run_pack("--model-only", self.paths[name], *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = re.search(r"original (\d+) bytes, compressed (\d+) bytes.*round trip ok", r.stdout)
        self.assertIsNotNone(m, r.stdout)
        self.assertEqual(int(m.group(1)), len(self.corpus[name]))
        return int(m.group(2))

    def test_corpus_roundtrip(self):
        self.assertIn("pe", self.corpus, "fixture.exe missing: build the pack_fixtures target")
        for name in self.corpus:
            with self.subTest(name=name):
                c = self.roundtrip(name, "--fast")
                if name == "zeros":
                    self.assertLess(c, 50)
                if name == "text":
                    self.assertLess(c, len(self.corpus[name]) // 6)
                if name == "random":
                    # the default model expands noise a little (3.2% since each context also
                    # tells the mixers how new it is: more weights to learn on nothing)
                    self.assertLess(c, len(self.corpus[name]) * 1.035 + 32)

    def test_x86_filter_roundtrip(self):
        for name in ("x86", "pe", "random", "one", "empty"):
            with self.subTest(name=name):
                self.roundtrip(name, "--fast", "--x86")

    def test_searched_roundtrip(self):
        fast = self.roundtrip("x86", "--fast", "--x86")
        searched = self.roundtrip("x86", "--x86", "--search", "40")
        self.assertLessEqual(searched, fast + 8)


def patched(data, edits):
    b = bytearray(data)
    for off, fmt, val in edits:
        struct.pack_into(fmt, b, off, val)
    return bytes(b)


class BadInputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-bad-")
        with open(fixture("fixture"), "rb") as f:
            cls.exe = f.read()
        cls.lfa = struct.unpack_from("<I", cls.exe, 0x3C)[0]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def refused(self, name, data, reason):
        p = os.path.join(self.tmp, name)
        with open(p, "wb") as f:
            f.write(data)
        out = p + ".out.exe"
        r = run_pack(p, "-o", out, "--fast")
        self.assertEqual(r.returncode, 1, f"{name}: rc {r.returncode}\n{r.stdout}\n{r.stderr}")
        self.assertRegex(r.stderr, reason)
        self.assertFalse(os.path.exists(out), "no output for a refused input")

    def test_truncated(self):
        for n in (0, 10, 100, 0x100, 0x300, len(self.exe) // 2):
            with self.subTest(n=n):
                self.refused(f"trunc{n}.exe", self.exe[:n], r"(?i)truncated|not a PE")

    def test_text_file(self):
        self.refused("notes.txt", b"This is a text file, not a program.\n" * 20, r"not a PE")

    def test_garbage(self):
        rng = random.Random(5)
        for i in range(20):
            data = bytearray(rng.getrandbits(8) for _ in range(rng.randrange(64, 4096)))
            data[0:2] = b"MZ"
            if i % 2:
                struct.pack_into("<I", data, 0x3C, 0x40)
                data[0x40:0x44] = b"PE\0\0"
                struct.pack_into("<H", data, 0x44, 0x14C)
                struct.pack_into("<H", data, 0x58, 0x10B)
            with self.subTest(i=i):
                p = os.path.join(self.tmp, f"garbage{i}.exe")
                with open(p, "wb") as f:
                    f.write(data)
                r = run_pack(p, "-o", p + ".out", "--fast")
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertTrue(r.stderr.startswith("pack: "), r.stderr)

    def test_pe64(self):
        fh = self.lfa + 4
        data = patched(self.exe, [(fh, "<H", 0x8664), (fh + 20, "<H", 0x20B)])
        self.refused("pe64.exe", data, r"64-bit|PE32\+")

    def test_dll(self):
        fh = self.lfa + 4
        ch = struct.unpack_from("<H", self.exe, fh + 18)[0]
        self.refused("lib.dll", patched(self.exe, [(fh + 18, "<H", ch | 0x2000)]), r"DLL")

    def test_exports_tls_ordinal_relocs(self):
        oh = self.lfa + 24
        dd = oh + 96
        self.refused("exports.exe", patched(self.exe, [(dd, "<I", 0x1000), (dd + 4, "<I", 40)]), r"export")
        self.refused("tls.exe", patched(self.exe, [(dd + 9 * 8, "<I", 0x1000), (dd + 9 * 8 + 4, "<I", 24)]), r"TLS")
        dllch = struct.unpack_from("<H", self.exe, oh + 70)[0]
        self.refused("aslr.exe", patched(self.exe, [(oh + 70, "<H", dllch | 0x40), (dd + 5 * 8, "<I", 0x1000),
                                                    (dd + 5 * 8 + 4, "<I", 8)]), r"relocations needed")
        self.refused("lowbase.exe", patched(self.exe, [(oh + 28, "<I", 0x10000)]), r"relocations needed")
        self.refused("huge.exe", patched(self.exe, [(oh + 56, "<I", 0x10000000)]), r"too large")

    def test_exports_that_are_not_dwords(self):
        import pefile
        with open(fixture("fixture_exports"), "rb") as f:
            exe = f.read()
        pe = pefile.PE(data=exe)
        d = pe.DIRECTORY_ENTRY_EXPORT.struct
        funcs = pe.get_offset_from_rva(d.AddressOfFunctions)
        code = pe.OPTIONAL_HEADER.AddressOfEntryPoint
        self.refused("export_code.exe", patched(exe, [(funcs, "<I", code)]), r"exports code")
        into_dir = pe.OPTIONAL_HEADER.DATA_DIRECTORY[0].VirtualAddress + 4
        self.refused("export_fwd.exe", patched(exe, [(funcs, "<I", into_dir)]), r"forwards export")
        self.refused("export_ordinal.exe", patched(exe, [(pe.get_offset_from_rva(
            pe.OPTIONAL_HEADER.DATA_DIRECTORY[0].VirtualAddress) + 24, "<I", 1)]), r"by ordinal only")

    def test_ordinal_unresolvable(self):
        import pefile
        pe = pefile.PE(data=self.exe)
        imp = pe.DIRECTORY_ENTRY_IMPORT[0]
        first = imp.struct.OriginalFirstThunk or imp.struct.FirstThunk
        off = pe.get_offset_from_rva(first)
        self.refused("ordinal.exe", patched(self.exe, [(off, "<I", 0x80120000)]), r"ordinal")


def section_table(exe):
    """(offset of the section table, number of sections) of a PE file's bytes."""
    lfa = struct.unpack_from("<I", exe, 0x3C)[0]
    nsec, opt = struct.unpack_from("<H", exe, lfa + 6)[0], struct.unpack_from("<H", exe, lfa + 20)[0]
    return lfa + 24 + opt, nsec


class Hardening(unittest.TestCase):
    """Issue 16 item 2: each case crashed, packed garbage or lost a file before its fix."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-hard-")
        with open(fixture("fixture"), "rb") as f:
            cls.exe = f.read()
        cls.lfa = struct.unpack_from("<I", cls.exe, 0x3C)[0]
        cls.src = os.path.join(cls.tmp, "fixture.exe")
        with open(cls.src, "wb") as f:
            f.write(cls.exe)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.tmp, name)

    def write(self, name, data):
        with open(self.path(name), "wb") as f:
            f.write(data)
        return self.path(name)

    def assert_one_line_error(self, r, pattern):
        self.assertEqual(r.returncode, 1, f"rc {r.returncode}\n{r.stdout}\n{r.stderr}")
        self.assertRegex(r.stderr, pattern)
        self.assertTrue(r.stderr.startswith("pack: "), r.stderr)
        self.assertEqual(r.stderr.count("\n"), 1, r.stderr)
        self.assertTrue(all(32 <= ord(c) < 127 for c in r.stderr.rstrip("\n")), repr(r.stderr))

    def test_file_alignment_out_of_range(self):
        # >= 0xFFFFF000 made align() wrap to 0 (segfault); 0 and non-powers of two are not PE
        oh = self.lfa + 24
        for fa in (0xFFFFF000, 0xFFFFFE00, 0x80000000, 0x10000, 0x300, 0):
            with self.subTest(fa=hex(fa)):
                p = self.write(f"fa{fa:x}.exe", patched(self.exe, [(oh + 36, "<I", fa)]))
                r = run_pack(p, "-o", p + ".out", "--fast")
                self.assert_one_line_error(r, r"FileAlignment")
                self.assertFalse(os.path.exists(p + ".out"))

    def test_raw_data_past_the_end_is_not_heap(self):
        # a FileAlignment that wraps, and the last section's raw data reaching past the end of
        # the file: it used to copy (and pack) whatever followed the file in the packer's heap
        oh = self.lfa + 24
        st, nsec = section_table(self.exe)
        last = st + 40 * (nsec - 1)
        grow = [(last + 8, "<I", 0x7000), (last + 16, "<I", 0x7000),
                (oh + 56, "<I", struct.unpack_from("<I", self.exe, last + 12)[0] + 0x7000)]
        data = patched(self.exe, [(oh + 36, "<I", 0xFFFFF000)] + grow)
        p = self.write("heap.exe", data)
        r = run_pack(p, "-o", p + ".out", "--fast")
        self.assert_one_line_error(r, r"FileAlignment|beyond the end")
        # with a valid alignment the same section is a truncated file
        p = self.write("heap2.exe", patched(self.exe, grow))
        r = run_pack(p, "-o", p + ".out", "--fast")
        self.assert_one_line_error(r, r"beyond the end of the file")

    def test_section_names_printed_safely(self):
        st, nsec = section_table(self.exe)
        # section 2 not page aligned, with a binary name; then with an empty name
        for name, shown in ((b"\x01\xfe\x1b[2J", r"\\x01\\xfe\\x1b\[2J"), (b"", r"#2")):
            with self.subTest(name=name):
                raw = name.ljust(8, b"\0")
                rva = struct.unpack_from("<I", self.exe, st + 40 + 12)[0]
                data = bytearray(patched(self.exe, [(st + 40 + 12, "<I", rva + 0x10)]))
                data[st + 40:st + 48] = raw
                p = self.write("names.exe", bytes(data))
                r = run_pack(p, "-o", p + ".out", "--fast")
                self.assert_one_line_error(r, "section " + shown + " not page aligned")

    def test_model_only_on_a_folder(self):
        r = run_pack("--model-only", self.tmp)
        self.assert_one_line_error(r, r"is a directory")
        self.assertNotIn("round trip ok", r.stdout)

    def test_unreadable_input(self):
        r = run_pack(self.path("missing.exe"), "-o", self.path("missing.out"), "--fast")
        self.assert_one_line_error(r, r"cannot read .*missing\.exe")

    def test_search_needs_a_number(self):
        for value in ("abc", "", "1x", "-1", "nan", "inf", "1e999"):
            with self.subTest(value=value):
                r = run_pack(self.src, "-o", self.path("s.out"), "--search", value)
                self.assert_one_line_error(r, r"--search")
                self.assertFalse(os.path.exists(self.path("s.out")))

    def test_output_equal_to_input(self):
        ref = run_pack(self.src, "-o", self.path("ref.exe"), "--fast")
        self.assertEqual(ref.returncode, 0, ref.stderr)
        inplace = self.write("inplace.exe", self.exe)
        r = run_pack(inplace, "-o", inplace, "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(inplace, "rb") as f, open(self.path("ref.exe"), "rb") as g:
            self.assertEqual(f.read(), g.read())
        # the headline's figures are the input's, not the overwritten file's
        figures = lambda out: re.sub(r"^pack: \S+: ", "", out).split("; pack ")[0]
        self.assertEqual(figures(r.stdout), figures(ref.stdout))

    def test_errors_before_the_exe_is_written(self):
        out = self.write("keep.exe", b"previous good exe")
        before = sorted(os.listdir(self.tmp))
        for extra, pattern in ((["--map", self.path("no.map")], r"map file"),
                               (["--report", self.path("nodir/r.txt")], r"cannot write"),
                               (["--json", self.path("nodir/r.json")], r"cannot write"),
                               (["--report", self.tmp], r"cannot write")):
            with self.subTest(extra=extra):
                r = run_pack(self.src, "-o", out, "--fast", *extra)
                self.assert_one_line_error(r, pattern)
                with open(out, "rb") as f:
                    self.assertEqual(f.read(), b"previous good exe")
        self.assertEqual(sorted(os.listdir(self.tmp)), before, "no file left behind")

    def test_full_disk_keeps_the_old_exe(self):
        # a file size limit makes the write fail half-way, as a full disk does
        import resource
        import signal
        out = self.write("old.exe", b"previous good exe")
        before = sorted(os.listdir(self.tmp))

        def limit():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        r = subprocess.run([PACK, self.src, "-o", out, "--fast"], capture_output=True, text=True,
                           timeout=test_time.scaled(60), preexec_fn=limit)
        self.assert_one_line_error(r, r"cannot write")
        with open(out, "rb") as f:
            self.assertEqual(f.read(), b"previous good exe")
        self.assertEqual(sorted(os.listdir(self.tmp)), before, "no partial file left behind")

    def device(self, name, minor):
        """A private node of the memory device `minor` (3 null, 7 full): other tests on the
        machine may replace the shared /dev nodes (issue 16 item 3 was that bug)."""
        path = self.path(name)
        if not os.path.exists(path):
            try:
                os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
            except PermissionError:
                path = "/dev/" + name  # not root: the shared node, which must be the device
        self.assertTrue(stat_is_char(path), f"{path} is not a character device")
        return path

    def test_writes_through_a_device(self):
        null, full = self.device("null", 3), self.device("full", 7)
        r = run_pack(self.src, "-o", null, "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(stat_is_char(null))
        r = run_pack(self.src, "-o", full, "--fast")
        self.assert_one_line_error(r, r"cannot write .*full: No space left on device")
        self.assertTrue(stat_is_char(full), "full is still the device")

    def test_writes_through_a_fifo(self):
        import threading
        ref = run_pack(self.src, "-o", self.path("ref2.exe"), "--fast")
        self.assertEqual(ref.returncode, 0, ref.stderr)
        fifo = self.path("fifo.exe")
        os.mkfifo(fifo)
        got = []
        reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()))
        reader.start()
        r = run_pack(self.src, "-o", fifo, "--fast")
        reader.join(30)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(stat.S_ISFIFO(os.lstat(fifo).st_mode), "still a FIFO")
        with open(self.path("ref2.exe"), "rb") as f:
            self.assertEqual(got, [f.read()])

    def test_writes_through_a_symlink(self):
        os.makedirs(self.path("real"), exist_ok=True)
        target = self.write("real/target.exe", b"old")
        link = self.path("link.exe")
        os.symlink(target, link)
        r = run_pack(self.src, "-o", link, "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.islink(link), "the link is still a link")
        with open(target, "rb") as f:
            self.assertEqual(f.read()[:2], b"MZ")
        os.symlink(self.path("real/nothing.exe"), self.path("dangling.exe"))
        r = run_pack(self.src, "-o", self.path("dangling.exe"), "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.islink(self.path("dangling.exe")))
        self.assertTrue(os.path.exists(self.path("real/nothing.exe")))

    def test_output_is_a_directory(self):
        os.makedirs(self.path("adir"), exist_ok=True)
        r = run_pack(self.src, "-o", self.path("adir"), "--fast")
        self.assert_one_line_error(r, r"is a directory")
        self.assertTrue(os.path.isdir(self.path("adir")))

    def test_permissions_follow_the_umask(self):
        for mask in (0o022, 0o027, 0o077):
            with self.subTest(umask=oct(mask)):
                out = self.path(f"perm{mask:o}.exe")
                r = subprocess.run([PACK, self.src, "-o", out, "--fast", "--json", out + ".json"],
                                   capture_output=True, text=True, timeout=test_time.scaled(60),
                                   preexec_fn=lambda: os.umask(mask))
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), 0o666 & ~mask)
                self.assertEqual(stat.S_IMODE(os.stat(out + ".json").st_mode), 0o666 & ~mask)
        # an existing output keeps its own mode
        out = self.write("mode.exe", b"x")
        os.chmod(out, 0o750)
        r = run_pack(self.src, "-o", out, "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), 0o750)


class Determinism(unittest.TestCase):
    """Issue 17 item 1: the same input gives the same bytes at any load (the search used to
    stop at a time budget, so a busy machine got another model and another exe)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-det-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def pack_twice(self, *args):
        """Pack once on a quiet machine and once under a parallel CPU load; both results."""
        results = []
        for loaded in (False, True):
            hogs = []
            if loaded:
                hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
                        for _ in range(2 * (os.cpu_count() or 2))]
            try:
                out = os.path.join(self.tmp, f"out{int(loaded)}.exe")
                r = run_pack(*args, "-o", out, "--json", out + ".json")
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(out, "rb") as f, open(out + ".json") as g:
                    figures = json.load(g)
                    del figures["pack_seconds"], figures["output"]
                    results.append((f.read(), figures))
            finally:
                for h in hogs:
                    h.kill()
                    h.wait()
        return results

    def test_same_bytes_under_load(self):
        for extra in ([], ["--search", "4"], ["--search", "40"]):
            with self.subTest(extra=extra):
                (exe0, js0), (exe1, js1) = self.pack_twice(fixture("fixture_big"), *extra)
                self.assertEqual(exe0, exe1)
                self.assertEqual(js0, js1)

    def test_model_only_under_load(self):
        p = os.path.join(self.tmp, "x86.bin")
        with open(p, "wb") as f:
            f.write(synth_x86(30000, 9))
        lines = []
        for loaded in (False, True):
            hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
                    for _ in range(2 * (os.cpu_count() or 2))] if loaded else []
            try:
                r = run_pack("--model-only", p, "--x86", "--search", "40")
            finally:
                for h in hogs:
                    h.kill()
                    h.wait()
            self.assertEqual(r.returncode, 0, r.stderr)
            lines.append(re.search(r"compressed (\d+) bytes \(\+(\d+)", r.stdout).groups())
        self.assertEqual(lines[0], lines[1])


def stat_is_char(path):
    return stat.S_ISCHR(os.stat(path).st_mode)


class WineSession:
    """The CTest Wine fixture's prefix and display (PACK_BUILD_DIR/wine), or, run by hand, a
    private Xvfb and prefix made the same way (tests/wine/wine_fixture.py)."""

    def __init__(self):
        assert shutil.which("wine") and shutil.which("wineboot"), "wine is not installed"
        build = os.environ.get("PACK_BUILD_DIR")
        if build and os.path.exists(os.path.join(wine_fixture.state_dir(build), "display")):
            self.build, self.owned = build, False
        else:
            self.build, self.owned = tempfile.mkdtemp(prefix="pack-wine-"), True
            wine_fixture.setup(self.build)
        self.env = wine_fixture.wine_env(self.build)

    def close(self):
        if self.owned:
            wine_fixture.cleanup(self.build)
            shutil.rmtree(self.build, ignore_errors=True)

    def run(self, exe, timeout=120):
        r = subprocess.run(["wine", exe], env=self.env, capture_output=True, timeout=test_time.scaled(timeout))
        return r.returncode, r.stdout

    def run_box(self, exe, timeout=60):
        """Run an exe that shows a message box (caption "Error"): wait for it, press Return in
        it (xdotool, as tests/wine/wine_e2e.py does) and return (exit code, the box's text from
        Wine's msgbox trace)."""
        env = dict(self.env, WINEDEBUG="+msgbox")
        err_path = exe + ".stderr"
        with open(err_path, "wb") as err:
            proc = subprocess.Popen(["wine", exe], env=env, stdout=subprocess.DEVNULL, stderr=err)
            try:
                t0 = time.time()
                while time.time() - t0 < test_time.scaled(timeout) and proc.poll() is None:
                    found = subprocess.run(["xdotool", "search", "--name", "^Error$"], env=env,
                                           capture_output=True, text=True).stdout.split()
                    if found:
                        time.sleep(0.5)
                        for w in found:
                            subprocess.run(["xdotool", "windowfocus", "--sync", w], env=env,
                                           stderr=subprocess.DEVNULL)
                            subprocess.run(["xdotool", "key", "Return"], env=env)
                    try:
                        proc.wait(timeout=0.5)
                    except subprocess.TimeoutExpired:
                        pass
            finally:
                if proc.poll() is None:
                    proc.kill()
                proc.wait()
        with open(err_path, "rb") as f:
            m = re.search(rb'trace:msgbox:MSGBOX_OnInit L"([^"]*)"', f.read())
        return proc.returncode, m.group(1).decode() if m else None


class WineRuns:
    """Mixin: cls.wine_session (a WineSession), cls.tmp removed at the end."""

    @classmethod
    def tearDownClass(cls):
        cls.wine_session.close()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def wine(self, exe):
        return self.wine_session.run(exe)


def pack_fixtures(tmp):
    """Both fixtures packed with their map, report and JSON sidecar: name -> (result, out,
    report, json)."""
    results = {}
    for name in FIXTURE_NAMES:
        out = os.path.join(tmp, name + ".packed.exe")
        rep = out + ".report.txt"
        js = out + ".pack.json"
        # the small fixture with the default model, the big one with a short search
        extra = ["--fast"] if name == "fixture" else ["--search", "30"]
        r = run_pack(fixture(name), "-o", out, "--map", fixture(name, ".map"), "--report", rep,
                     "--json", js, *extra)
        results[name] = (r, out, rep, js)
    return results


class PackedOutput(unittest.TestCase):
    """The packed fixtures as files: headline, pefile, report and JSON sidecar."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-out-")
        cls.results = pack_fixtures(cls.tmp)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_pack_succeeds_and_headline(self):
        for name in FIXTURE_NAMES:
            with self.subTest(name=name):
                r, out, rep, js = self.results[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertRegex(r.stdout, r"packed \d+ bytes, unpacked \d+ bytes; stream \d+ bytes = "
                                           r"[0-9.]+ x best raw LZMA \d+ \(x86, lc\d lp\d pb\d\); "
                                           r"fixed cost \d+ bytes \(headers \d+ .*\) \+ padding \d+; ")
                self.assertRegex(r.stdout, r"pack [0-9.]+s, depack [0-9.]+s")
                self.assertLess(os.path.getsize(out), os.path.getsize(fixture(name)))

    def test_pefile_clean(self):
        import pefile
        for name in FIXTURE_NAMES:
            with self.subTest(name=name):
                r, out, rep, js = self.results[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                pe = pefile.PE(out)
                pe.full_load()
                self.assertEqual(pe.get_warnings(), [])
                src = pefile.PE(fixture(name))
                oh, fh = pe.OPTIONAL_HEADER, pe.FILE_HEADER
                self.assertEqual(fh.Machine, 0x14C)
                self.assertTrue(fh.Characteristics & 0x0001, "RELOCS_STRIPPED")
                self.assertFalse(fh.Characteristics & 0x2000, "not a DLL")
                self.assertFalse(oh.DllCharacteristics & 0x0040, "DYNAMIC_BASE cleared")
                self.assertEqual(oh.DATA_DIRECTORY[5].Size, 0, "no relocations")
                self.assertEqual(oh.DATA_DIRECTORY[9].Size, 0, "no TLS")
                self.assertEqual(oh.FileAlignment, 0x200)
                self.assertEqual(oh.SectionAlignment, 0x1000)
                self.assertLessEqual(oh.SizeOfHeaders, oh.AddressOfEntryPoint)
                self.assertEqual(oh.SizeOfHeaders % oh.FileAlignment, 0)
                self.assertEqual(oh.ImageBase % 0x10000, 0)
                self.assertGreaterEqual(oh.ImageBase, 0x10000)
                for f in ("SizeOfStackReserve", "SizeOfStackCommit", "SizeOfHeapReserve", "SizeOfHeapCommit",
                          "Subsystem"):
                    self.assertEqual(getattr(oh, f), getattr(src.OPTIONAL_HEADER, f), f)
                # original sections land at their original addresses
                shift = src.OPTIONAL_HEADER.ImageBase - oh.ImageBase
                self.assertEqual(shift % 0x10000, 0)
                end = 0x1000
                for s in pe.sections:
                    self.assertEqual(s.VirtualAddress, end, "sections contiguous")
                    end = s.VirtualAddress + (s.Misc_VirtualSize + 0xFFF) // 0x1000 * 0x1000
                    self.assertFalse((s.Characteristics & 0x80000000) and (s.Characteristics & 0x20000000),
                                     "no W+X section")
                    self.assertEqual(s.PointerToRawData % 0x200, 0)
                    self.assertEqual(s.SizeOfRawData % 0x200, 0)
                self.assertEqual(oh.SizeOfImage, end)
                ep = pe.get_section_by_rva(oh.AddressOfEntryPoint)
                self.assertTrue(ep.Characteristics & 0x20000000, "entry point executable")
                # the original image lands in one RW section without file data; stage 2 gives
                # each original section its own protection once it is unpacked (pack_wine
                # checks them at run time with fixture_mem)
                for s in src.sections:
                    d = pe.get_section_by_rva(s.VirtualAddress + shift)
                    self.assertIsNotNone(d)
                    self.assertEqual(d.SizeOfRawData, 0)
                    self.assertTrue(d.Characteristics & 0x80000000, "writable until stage 2 runs")
                self.assertEqual(len(pe.sections), 2)
                imports = {(e.dll.lower(), i.name) for e in pe.DIRECTORY_ENTRY_IMPORT for i in e.imports}
                self.assertEqual(imports, {(b"kernel32.dll", b"GetModuleHandleA"),
                                           (b"kernel32.dll", b"GetProcAddress")})
                self.assertEqual(os.path.getsize(out) % 0x200, 0)

    def test_report(self):
        for name in FIXTURE_NAMES:
            with self.subTest(name=name):
                r, out, rep, js = self.results[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(rep) as f:
                    text = f.read()
                for part in ("headers", "stub", "code (compressed)", "data (compressed)",
                             "import names (compressed)", "packed file"):
                    self.assertIn(part, text)
                self.assertRegex(text, r"\n\s+[0-9.]+\s+\d+\s+[0-9.]+\s+0x[0-9a-f]{8} entry@0\n")
                self.assertRegex(text, r"\n\s+[0-9.]+\s+\d+\s+[0-9.]+\s+0x[0-9a-f]{8} _?mix\b")
                total = float(re.search(r"compressed stream total\s+(\d+)", text).group(1))
                per_sym = sum(float(m.group(1)) for m in
                              re.finditer(r"^\s+([0-9.]+)\s+\d+\s+[0-9.]+\s+0x[0-9a-f]{8} ", text, re.M))
                # symbols cover the sections (not the import names), within rounding
                self.assertLess(per_sym, total + 8)
                self.assertGreater(per_sym, total * 0.8)


    def test_dword_exports(self):
        # issue 15 item 6: NvOptimusEnablement and AmdPowerXpressRequestHighPerformance, DWORD
        # 1, exported by the packed exe from values stored uncompressed in the file
        import pefile
        out = os.path.join(self.tmp, "exports.packed.exe")
        r = run_pack(fixture("fixture_exports"), "-o", out, "--fast")
        self.assertEqual(r.returncode, 0, r.stderr)
        pe = pefile.PE(out)
        pe.full_load()
        self.assertEqual(pe.get_warnings(), [])
        found = {e.name: (e.address, e.forwarder) for e in pe.DIRECTORY_ENTRY_EXPORT.symbols}
        self.assertEqual(set(found), {b"NvOptimusEnablement", b"AmdPowerXpressRequestHighPerformance"})
        for name, (rva, forwarder) in found.items():
            self.assertIsNone(forwarder, name)
            self.assertEqual(pe.get_dword_at_rva(rva), 1, name)
            section = pe.get_section_by_rva(rva)
            self.assertGreater(section.SizeOfRawData, 0, "the value is in the file, not unpacked")
        src = pefile.PE(fixture("fixture_exports"))
        self.assertEqual({e.name for e in src.DIRECTORY_ENTRY_EXPORT.symbols}, set(found))

    def test_unaligned_layout(self):
        # --unaligned: the file ends at .pack's last byte (SizeOfRawData not a multiple of
        # FileAlignment); pefile loads it without a warning; pack_wine runs it
        import pefile
        out = os.path.join(self.tmp, "unaligned.exe")
        r = run_pack(fixture("fixture_big"), "-o", out, "--unaligned", "--json", out + ".json")
        self.assertEqual(r.returncode, 0, r.stderr)
        aligned = self.results["fixture_big"][1]
        with open(out + ".json") as f:
            j = json.load(f)
        self.assertEqual(j["parts"]["padding"], 0)
        size = os.path.getsize(out)
        self.assertNotEqual(size % 0x200, 0)
        pe = pefile.PE(out)
        pe.full_load()
        self.assertEqual(pe.get_warnings(), [])
        self.assertEqual(pe.sections[0].PointerToRawData + pe.sections[0].SizeOfRawData, size)
        self.assertLess(size, 0x200 + pe.sections[0].SizeOfRawData + 0x200)
        self.assertEqual(os.path.getsize(aligned) % 0x200, 0, "the default layout stays aligned")

    def test_json_sidecar(self):
        for name in FIXTURE_NAMES:
            with self.subTest(name=name):
                r, out, rep, js = self.results[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(js) as f:
                    j = json.load(f)
                self.assertEqual(j["packed_bytes"], os.path.getsize(out))
                self.assertEqual(j["unpacked_bytes"], os.path.getsize(fixture(name)))
                p = j["parts"]
                # the file is its parts: only alignment gaps of a few bytes between them
                raw = p["headers"] + p["stub_stage1"] + p["import_table"] + p["exports"] + \
                    p["stub_stage2"] + j["stream_bytes"] + p["padding"]
                self.assertGreaterEqual(j["packed_bytes"] - raw, 0)
                self.assertLess(j["packed_bytes"] - raw, 16)
                self.assertEqual(j["fixed_bytes"], j["packed_bytes"] - j["stream_bytes"] - p["padding"])
                self.assertGreater(j["best_raw_lzma_bytes"], 0)
                coded = p["segment_table"] + p["code"] + p["data"] + p["import_names"]
                self.assertLess(abs(coded - j["stream_bytes"]), 8 + 0.002 * coded)
                # the symbols are the report's, figure for figure
                with open(rep) as f:
                    text = f.read()
                rows = re.findall(r"^\s+([0-9.]+)\s+(\d+)\s+[0-9.]+\s+(0x[0-9a-f]{8}) ", text, re.M)
                self.assertGreater(len(rows), 10)
                self.assertEqual(sorted((float(a), int(b), c) for a, b, c in rows),
                                 sorted((e["packed"], e["size"], e["address"]) for e in j["symbols"]))
                self.assertTrue(any(e["name"].startswith("entry@0") for e in j["symbols"]))


class WineFixtures(WineRuns, unittest.TestCase):
    """Pack the fixtures, run packed and unpacked under one Wine prefix."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-wine-")
        cls.results = pack_fixtures(cls.tmp)
        cls.wine_session = WineSession()

    def test_same_behaviour_under_wine(self):
        for name in FIXTURE_NAMES:
            with self.subTest(name=name):
                r, out, rep, js = self.results[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                rc0, out0 = self.wine(fixture(name))
                rc1, out1 = self.wine(out)
                self.assertIn(b"checksum", out0)
                self.assertNotEqual(rc0, 0)
                self.assertEqual((rc1, out1), (rc0, out0))


class WineHardening(WineRuns, unittest.TestCase):
    """Inputs the packed exe used to get wrong (issue 16 item 2), run packed and unpacked."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-wine-hard-")
        cls.cases = {}
        # resources: LoadStringA and LoadResource read data entries whose RVAs must move
        cls.cases["resources"] = fixture("fixture_res")
        # an import directory of Size 0: loaders walk the descriptors whatever the size says
        with open(fixture("fixture"), "rb") as f:
            exe = f.read()
        dd = struct.unpack_from("<I", exe, 0x3C)[0] + 24 + 96
        p = os.path.join(cls.tmp, "imports_size0.exe")
        with open(p, "wb") as f:
            f.write(patched(exe, [(dd + 8 + 4, "<I", 0)]))
        cls.cases["imports_size0"] = p
        # DWORD exports (issue 15 item 6): GetProcAddress on itself reads them back
        cls.cases["exports"] = fixture("fixture_exports")
        # issue 17 item 3: the layout whose file size is not a multiple of 512 (--unaligned)
        cls.cases["unaligned"] = fixture("fixture_big")
        cls.packed = {}
        for name, src in list(cls.cases.items()) + [("memory", fixture("fixture_mem"))]:
            out = os.path.join(cls.tmp, name + ".packed.exe")
            extra = ["--unaligned"] if name == "unaligned" else []
            cls.packed[name] = (run_pack(src, "-o", out, "--fast", *extra), out)
        cls.wine_session = WineSession()

    def test_model_memory_is_freed(self):
        # issue 17 item 4: the model's arena (hash table, mixers, history) was part of the
        # image and stayed for the whole run; at the original entry point the packed exe's
        # working set and commit must be within 1 MB of the unpacked one's
        r, out = self.packed["memory"]
        self.assertEqual(r.returncode, 0, r.stderr)
        pattern = rb"working set (\d+) KB \(peak (\d+) KB\), commit (\d+) KB"
        rc0, out0 = self.wine(fixture("fixture_mem"))
        rc1, out1 = self.wine(out)
        self.assertEqual(rc1, rc0)
        # the same checksum, and the same protections of code, constants and variables
        self.assertEqual(out1.split(b";")[0], out0.split(b";")[0])
        self.assertIn(b"protect 20 2 ", out0)
        ws0, peak0, commit0 = map(int, re.search(pattern, out0).groups())
        ws1, peak1, commit1 = map(int, re.search(pattern, out1).groups())
        print(f"\nunpacked: working set {ws0} KB, commit {commit0} KB; packed: working set "
              f"{ws1} KB (peak {peak1} KB while unpacking), commit {commit1} KB", file=sys.stderr)
        self.assertLess(ws1, ws0 + 1024)
        self.assertLess(commit1, commit0 + 1024)

    def test_missing_import_shows_a_box(self):
        # issue 15 item 9: stage 2 checks LoadLibraryA / GetProcAddress; a missing DLL or
        # function (or ordinal: its DLL is named) gives a message box naming it, then exit 1
        import pefile
        with open(fixture("fixture"), "rb") as f:
            exe = f.read()
        pe = pefile.PE(data=exe)
        user32 = next(e for e in pe.DIRECTORY_ENTRY_IMPORT if e.dll.lower() == b"user32.dll")
        ordinal_at = pe.get_offset_from_rva(user32.struct.OriginalFirstThunk)
        cases = {"CharUpperX": exe.replace(b"CharUpperA", b"CharUpperX"),
                 "USERXX.dll": exe.replace(b"USER32.dll", b"USERXX.dll"),
                 "USER32.dll": patched(exe, [(ordinal_at, "<I", 0x80007FFF)])}
        for name, data in cases.items():
            with self.subTest(missing=name):
                self.assertNotEqual(data, exe)
                src = os.path.join(self.tmp, f"missing_{name}.exe")
                with open(src, "wb") as f:
                    f.write(data)
                r = run_pack(src, "-o", src + ".packed.exe", "--fast")
                self.assertEqual(r.returncode, 0, r.stderr)
                code, text = self.wine_session.run_box(src + ".packed.exe")
                self.assertEqual(code, 1, "exit code 1 after the box")
                self.assertEqual(text, name, "the box names what is missing")

    def test_packed_runs_like_unpacked(self):
        for name, src in self.cases.items():
            with self.subTest(name=name):
                r, out = self.packed[name]
                self.assertEqual(r.returncode, 0, r.stderr)
                rc0, out0 = self.wine(src)
                self.assertIn(b"checksum", out0)
                if name == "exports":
                    self.assertIn(b"; exports 1 1", out0)
                if name == "resources":
                    self.assertIn(b"string 22 'packed strings survive'; rcdata 29 bytes 'resource payload",
                                  out0)
                self.assertEqual(self.wine(out), (rc0, out0))


class StubCorpus(WineRuns, unittest.TestCase):
    """Stage 2 (stage2.asm) is a hand translation of model.h's decoder: pack
    encodes and verifies with model.h, so any divergence of the asm shows up
    only when the real stub runs.  Pack a corpus of variants of fixture_big
    (its float table replaced by data of different kinds, each a different
    input to the models, the match model and the x86 parser), each with the
    default model and with a searched one (other masks, selectors, match
    lengths, x86 contexts), run packed and unpacked under Wine and compare."""

    KINDS = ("random", "zeros", "x86", "text", "runs", "ramp")

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="pack-corpus-")
        with open(fixture("fixture_big"), "rb") as f:
            exe = f.read()
        # ftab starts with V(0..3) = -7, -6.484375, -4.96875, -2.453125 (exact floats)
        off = exe.find(struct.pack("<4f", -7.0, -6.484375, -4.96875, -2.453125))
        assert off > 0, "float table of fixture_big not found"
        n = 16384
        rng = random.Random(7)
        text = "".join(f"uniform vec3 light{i % 23}; color += texture(t{i % 5}, uv * {i}.5).rgb;\n"
                       for i in range(400)).encode()
        payload = {
            "random": bytes(rng.getrandbits(8) for _ in range(n)),
            "zeros": bytes(n),
            "x86": synth_x86(n, 3),
            "text": text,
            "runs": b"".join(bytes([rng.randrange(4)]) * rng.randrange(1, 40) for _ in range(2000)),
            "ramp": bytes((i * 7 + (i >> 5)) & 255 for i in range(n)),
        }
        cls.cases = []
        for kind in cls.KINDS:
            data = bytearray(exe)
            blob = payload[kind][:n]
            data[off:off + len(blob)] = blob
            src = os.path.join(cls.tmp, kind + ".exe")
            with open(src, "wb") as f:
                f.write(data)
            for mode, extra in (("fast", ["--fast"]), ("search", ["--search", "30"])):
                out = os.path.join(cls.tmp, f"{kind}.{mode}.packed.exe")
                r = run_pack(src, "-o", out, *extra)
                cls.cases.append((kind, mode, src, out, r))
        cls.wine_session = WineSession()

    def test_stub_decodes_corpus_under_wine(self):
        self.assertEqual(len(self.cases), 2 * len(self.KINDS))
        for kind, mode, src, out, r in self.cases:
            with self.subTest(kind=kind, mode=mode):
                self.assertEqual(r.returncode, 0, r.stderr)
                rc0, out0 = self.wine(src)
                self.assertIn(b"checksum", out0)
                self.assertEqual(self.wine(out), (rc0, out0))


if __name__ == "__main__":
    unittest.main()
