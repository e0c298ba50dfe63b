"""Mutants of the project's own PE files for the packer's fuzz target (fuzz.py pack).

A mutant is the bytes of one of the build's exes with one structured change: a truncation, a
header or table field set to an edge value, a section name made binary, or bytes flipped.
Offsets follow the PE/COFF layout (Microsoft's "PE Format" specification): the DOS header's
e_lfanew at 0x3C, the COFF header after the "PE\\0\\0" signature, the PE32 optional header
(data directories at +96), then the section table (40 bytes a row)."""
import struct

# Edge values for a 32-bit field: zero, one, signs, alignments, "almost 4 GB" (align() of
# 0xFFFFF000 overflowed in the packer), all ones.
EDGES32 = [0, 1, 2, 3, 0x7F, 0x80, 0xFF, 0x100, 0x1FF, 0x200, 0x1000, 0xFFFF, 0x10000, 0x7FFFFFFF,
           0x80000000, 0xFFFFF000, 0xFFFFFFFE, 0xFFFFFFFF, 0x0C000000, 0x0C000001]
KEY_FIELDS = ("FileAlignment", "SectionAlignment", "SizeOfImage", "SizeOfHeaders", "NumberOfSections",
              "SizeOfOptionalHeader", "e_lfanew", "AddressOfEntryPoint", "ImageBase", "Import directory",
              "IAT directory", "BaseReloc directory", "Resource directory", "SizeOfRawData",
              "PointerToRawData", "VirtualSize", "VirtualAddress", "NumberOfRvaAndSizes", "import descriptor")
EDGES16 = [0, 1, 2, 0x7F, 0x80, 0xFF, 0x100, 0x7FFF, 0x8000, 0xFFFF]


class Pe:
    """Where the fields are in one PE32 image (no validation: the inputs are our own exes)."""

    def __init__(self, data):
        self.data = bytes(data)
        self.lfanew = struct.unpack_from("<I", data, 0x3C)[0]
        self.coff = self.lfanew + 4
        self.opt = self.coff + 20
        self.sections_count = struct.unpack_from("<H", data, self.coff + 2)[0]
        opt_size = struct.unpack_from("<H", data, self.coff + 16)[0]
        self.section_table = self.opt + opt_size
        self.dirs = self.opt + 96

    def u32(self, offset):
        return struct.unpack_from("<I", self.data, offset)[0]

    def section(self, i):
        base = self.section_table + 40 * i
        return {"header": base, "name": self.data[base:base + 8].rstrip(b"\0").decode("latin-1"),
                "vsize": self.u32(base + 8), "rva": self.u32(base + 12),
                "raw_size": self.u32(base + 16), "raw": self.u32(base + 20)}

    def rva_to_offset(self, rva):
        for i in range(self.sections_count):
            s = self.section(i)
            if s["rva"] <= rva < s["rva"] + max(s["vsize"], s["raw_size"]) and rva - s["rva"] < s["raw_size"]:
                return s["raw"] + rva - s["rva"]
        return None

    def fields(self):
        """(name, offset, size) of every header field worth mutating."""
        f = [("e_lfanew", 0x3C, 4), ("e_magic", 0, 2), ("PE signature", self.lfanew, 4)]
        coff = [("Machine", 0, 2), ("NumberOfSections", 2, 2), ("PointerToSymbolTable", 8, 4),
                ("SizeOfOptionalHeader", 16, 2), ("Characteristics", 18, 2)]
        f += [(n, self.coff + o, s) for n, o, s in coff]
        opt = [("Magic", 0, 2), ("SizeOfCode", 4, 4), ("AddressOfEntryPoint", 16, 4),
               ("BaseOfCode", 20, 4), ("BaseOfData", 24, 4), ("ImageBase", 28, 4),
               ("SectionAlignment", 32, 4), ("FileAlignment", 36, 4),
               ("MajorSubsystemVersion", 48, 2), ("SizeOfImage", 56, 4), ("SizeOfHeaders", 60, 4),
               ("CheckSum", 64, 4), ("Subsystem", 68, 2), ("DllCharacteristics", 70, 2),
               ("SizeOfStackReserve", 72, 4), ("SizeOfStackCommit", 76, 4),
               ("SizeOfHeapReserve", 80, 4), ("LoaderFlags", 88, 4), ("NumberOfRvaAndSizes", 92, 4)]
        f += [(n, self.opt + o, s) for n, o, s in opt]
        dir_names = ["Export", "Import", "Resource", "Exception", "Security", "BaseReloc", "Debug",
                     "Architecture", "GlobalPtr", "TLS", "LoadConfig", "BoundImport", "IAT",
                     "DelayImport", "CLR", "Reserved"]
        for i, n in enumerate(dir_names):
            f += [("%s directory RVA" % n, self.dirs + 8 * i, 4),
                  ("%s directory Size" % n, self.dirs + 8 * i + 4, 4)]
        for i in range(self.sections_count):
            s = self.section(i)
            for n, o, size in (("VirtualSize", 8, 4), ("VirtualAddress", 12, 4),
                               ("SizeOfRawData", 16, 4), ("PointerToRawData", 20, 4),
                               ("NumberOfRelocations", 32, 2), ("Characteristics", 36, 4)):
                f.append(("section %s %s" % (s["name"], n), s["header"] + o, size))
        # The import descriptors (20 bytes each, up to the null one) and their first thunks.
        imports = self.rva_to_offset(self.u32(self.dirs + 8))
        for k in range(16):
            if imports is None or imports + 20 * (k + 1) > len(self.data):
                break
            base = imports + 20 * k
            if self.data[base:base + 20] == bytes(20):
                break
            for n, o in (("OriginalFirstThunk", 0), ("Name", 12), ("FirstThunk", 16)):
                f.append(("import descriptor %d %s" % (k, n), base + o, 4))
            thunk = self.rva_to_offset(self.u32(base)) if self.u32(base) else None
            if thunk is not None:
                f.append(("import descriptor %d first thunk" % k, thunk, 4))
        return [x for x in f if x[1] + x[2] <= len(self.data)]


def put(data, offset, size, value):
    out = bytearray(data)
    struct.pack_into("<I" if size == 4 else "<H", out, offset, value & (0xFFFFFFFF if size == 4 else 0xFFFF))
    return bytes(out)


def mutate(data, rng):
    """(label, mutant bytes) of `data`, chosen by `rng`."""
    pe = Pe(data)
    resources = pe.rva_to_offset(pe.u32(pe.dirs + 16)) if pe.u32(pe.dirs + 16) else None
    kind = rng.choices(["truncate", "field", "field2", "layout", "section name", "flip", "flip headers",
                        "resource"], weights=[3, 6, 2, 2, 1, 3, 2, 4 if resources is not None else 0])[0]
    if kind == "resource":
        # The resource tree (directories, entries, data entries holding RVAs, which the packer
        # moves by its stub area): a dword of it set to an edge value or bytes flipped.
        size = max(4, min(pe.u32(pe.dirs + 20), len(data) - resources))
        out = bytearray(data)
        if rng.random() < 0.5:
            at = resources + 4 * rng.randrange(size // 4)
            value = rng.choice(EDGES32 + [pe.u32(at) + 1, pe.u32(at) ^ 0x80000000, rng.getrandbits(32)])
            struct.pack_into("<I", out, at, value & 0xFFFFFFFF)
            return "resource tree dword at 0x%X -> 0x%X" % (at, value & 0xFFFFFFFF), bytes(out)
        where = sorted(resources + rng.randrange(size) for _ in range(rng.choice([1, 2, 8])))
        for w in where:
            out[w] ^= 1 << rng.randrange(8)
        return "resource tree byte(s) flipped at %s" % ",".join("0x%X" % w for w in where), bytes(out)
    if kind == "layout":
        # A section whose raw data runs past the end of the file, with a FileAlignment that
        # makes the rounding arithmetic wrap (align(x, 0xFFFFF000) overflows 32 bits).
        # Mostly the last section: only its VirtualSize can grow without overlapping the next.
        last = pe.sections_count - 1
        i = last if rng.random() < 0.6 else rng.randrange(pe.sections_count)
        sec = pe.section(i)
        alignment = rng.choice([0xFFFFF000, 0xFFFFFFFF] * 3 + [0x80000000, 0x200, 0x10000, 0])
        raw_size = max(len(data) - sec["raw"], 0) + rng.choice([1, 0x200, 0x1000, 0x7000])
        # VirtualSize as large as SizeOfImage allows, so that the bytes to copy (the smaller of
        # the two sizes) also run past the end.
        size_image = pe.u32(pe.opt + 56)
        vsize = max(size_image - sec["rva"], sec["vsize"]) if rng.random() < 0.7 else sec["vsize"]
        out = put(put(data, pe.opt + 36, 4, alignment), sec["header"] + 16, 4, raw_size)
        out = put(out, sec["header"] + 8, 4, vsize)
        return ("FileAlignment 0x%X, section %s SizeOfRawData 0x%X VirtualSize 0x%X (past the end "
                "of the file)" % (alignment, sec["name"], raw_size, vsize)), out
    if kind == "truncate":
        # Biased to the interesting places: inside the headers, at and around section starts.
        points = [pe.section(i)["raw"] for i in range(pe.sections_count)] + [pe.section_table, pe.opt, 0x40]
        where = rng.choice([rng.randrange(len(data)), rng.choice(points) + rng.randint(-2, 2)])
        where = min(max(where, 0), len(data) - 1)
        return "truncated to %d of %d bytes" % (where, len(data)), data[:where]
    if kind in ("field", "field2"):
        out, labels = data, []
        for _ in range(1 if kind == "field" else 2):
            fields = pe.fields()
            # Half the time one of the fields the layout is computed from (where a packer's
            # arithmetic overflows or its bounds checks hide), else any field.
            key = [f for f in fields if any(k in f[0] for k in KEY_FIELDS)]
            name, offset, size = rng.choice(key if key and rng.random() < 0.5 else fields)
            old = struct.unpack_from("<I" if size == 4 else "<H", out, offset)[0]
            edges = EDGES32 if size == 4 else EDGES16
            value = rng.choice(edges + [old + 1, old - 1, old * 2, old ^ (1 << rng.randrange(size * 8)),
                                        rng.getrandbits(size * 8)])
            out = put(out, offset, size, value)
            labels.append("%s 0x%X -> 0x%X" % (name, old, value & (0xFFFFFFFF if size == 4 else 0xFFFF)))
        return "; ".join(labels), out
    if kind == "section name":
        i = rng.randrange(pe.sections_count)
        name = rng.choice([bytes(8), b"\xff\xfe\x01\x02\x80\x90\x00\x00", b"\n\r\t\x1b[2J",
                           bytes(rng.getrandbits(8) for _ in range(8))])
        out = bytearray(data)
        out[pe.section(i)["header"]:pe.section(i)["header"] + 8] = name.ljust(8, b"\0")[:8]
        return "section %d name %r" % (i, name), bytes(out)
    # Flips: anywhere, or in the headers only.
    out = bytearray(data)
    limit = len(data) if kind == "flip" else min(len(data), pe.section_table + 40 * pe.sections_count)
    count = rng.choice([1, 1, 2, 4, 16])
    where = sorted(rng.randrange(limit) for _ in range(count))
    for w in where:
        out[w] ^= 1 << rng.randrange(8) if rng.random() < 0.7 else rng.randrange(1, 256)
    return "%d byte(s) flipped at %s" % (count, ",".join("0x%X" % w for w in where)), bytes(out)


def raw_data_past_end(data):
    """Sections whose data to load lies outside the file (a truncated or malformed file, which
    the packer documents as refused), as names; [] when the file is too broken to say."""
    try:
        pe = Pe(data)
        out = []
        for i in range(min(pe.sections_count, 96)):
            sec = pe.section(i)
            if sec["header"] + 40 > len(data):
                break
            # What a loader copies: SizeOfRawData bytes, at most VirtualSize (0: SizeOfRawData).
            needed = min(sec["raw_size"], sec["vsize"] or sec["raw_size"])
            if needed and sec["raw"] + needed > len(data):
                out.append(sec["name"] or "#%d" % i)
        return out
    except struct.error:
        return []


def import_dlls(data):
    """How many DLLs the loader imports for this file: descriptors from the import directory's
    RVA up to the null one (the Windows loader walks them so, whatever the directory's Size
    says); None when the table cannot be read."""
    try:
        pe = Pe(data)
        rva = pe.u32(pe.dirs + 8)
        if not rva:
            return 0
        at = pe.rva_to_offset(rva)
        if at is None:
            return None
        for k in range(64):
            row = data[at + 20 * k:at + 20 * (k + 1)]
            if len(row) < 20:
                return None
            if row == bytes(20):
                return k
        return None
    except struct.error:
        return None
