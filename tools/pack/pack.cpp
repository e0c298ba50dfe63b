// pack - executable packer for the intro (32-bit PE, no relocations).
//
//   pack IN.exe -o OUT.exe [--map FILE.map] [--report FILE] [--fast] [--search SECONDS] [-v]
//   pack --model-only FILE [--x86] [--fast] [--search SECONDS]
//
// Output layout (kkrunchy-like, but W^X sections so that pefile raises no
// "RWX section" warning):
//   headers  0x200 bytes in the file, one page in memory
//   .pack    RX   stage 1 (stage1.asm) | 2-entry kernel32 IAT | stage 2 (stage2.asm
//                 + metadata, order-0/1 compressed) | compressed stream; its
//                 virtual size reaches up to the original first section
//   original image: consecutive original sections merged by class into RX
//                 (code) or RW (data) sections without file data, at their
//                 original RVA + D; ImageBase is lowered by D (a 64 KB multiple)
//                 so every original address stays the same: no relocations
//   .bss     RW   stage 2 runs here | stage-1 counters | model memory + history
// Start-up: stage 1 VirtualProtects and decodes stage 2, which makes the
// original range RWX, decodes the stream, copies the segments, undoes the x86
// filter, fills the IATs, sets every original section's own protection and
// returns the entry point; stage 1 restores the loader's registers and
// returns into it.
//
// The stream: [segment/protection table][code sections, x86-filtered]
// [data sections][import name list], coded as two parts (code, data) with a
// config each that the search picks at pack time (model.h, codec.h).
#include "codec.h"
#include "pack_stage1.h"
#include "pack_stage2.h"

#include <algorithm>
#include <cxxabi.h>
#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using Bytes = std::vector<uint8_t>;

namespace {

struct Refuse : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void refuse(const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    throw Refuse(buf);
}

bool read_file(const std::string &path, Bytes &out)
{
    FILE *f = fopen(path.c_str(), "rb");
    if (!f) return false;
    out.clear();
    uint8_t buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
        out.insert(out.end(), buf, buf + n);
        if (out.size() > (256u << 20)) { fclose(f); refuse("input file too large (> 256 MB)"); }
    }
    fclose(f);
    return true;
}

uint32_t rd16(const Bytes &b, size_t o)
{
    if (o + 2 > b.size() || o + 2 < o) refuse("truncated or malformed PE (read at 0x%zx past the end)", o);
    return b[o] | b[o + 1] << 8;
}
uint32_t rd32(const Bytes &b, size_t o)
{
    if (o + 4 > b.size() || o + 4 < o) refuse("truncated or malformed PE (read at 0x%zx past the end)", o);
    return b[o] | b[o + 1] << 8 | b[o + 2] << 16 | (uint32_t)b[o + 3] << 24;
}
void wr16(Bytes &b, size_t o, uint32_t v) { b[o] = (uint8_t)v; b[o + 1] = (uint8_t)(v >> 8); }
void wr32(Bytes &b, size_t o, uint32_t v)
{
    for (int i = 0; i < 4; i++) b[o + i] = (uint8_t)(v >> (8 * i));
}
void put32(Bytes &b, uint32_t v)
{
    for (int i = 0; i < 4; i++) b.push_back((uint8_t)(v >> (8 * i)));
}
uint32_t align(uint32_t v, uint32_t a) { return (v + a - 1) / a * a; }

struct Section {
    std::string name;
    uint32_t vsize, rva, rawsize, rawptr, ch;
};

struct Import {
    std::string dll;
    uint32_t iat_rva;
    std::vector<std::string> names;  // "\x01" + lo + hi for ordinals
};

struct PE {
    uint32_t base = 0, entry = 0, size_image = 0, sec_align = 0, file_align = 0, size_headers = 0;
    uint32_t file_ch = 0, subsystem = 0, dll_ch = 0;
    uint32_t stack_res = 0, stack_com = 0, heap_res = 0, heap_com = 0;
    uint32_t os_ver = 0, img_ver = 0, sub_ver = 0, linker_ver = 0;
    uint32_t dir_rva[16] = {}, dir_size[16] = {};
    std::vector<Section> secs;
    Bytes img;  // the mapped image
    std::vector<Import> imports;
    std::vector<std::string> notes;
};

// Parse and check everything; refuse what cannot be packed correctly.
PE parse_pe(const Bytes &f)
{
    PE pe;
    if (f.size() < 64) refuse("truncated file (%zu bytes): not a PE executable", f.size());
    if (f[0] != 'M' || f[1] != 'Z') refuse("not a PE executable (no MZ signature)");
    uint32_t lfa = rd32(f, 0x3C);
    if (lfa > f.size() || rd32(f, lfa) != 0x00004550) refuse("not a PE executable (no PE signature)");
    uint32_t fh = lfa + 4;
    uint32_t machine = rd16(f, fh);
    uint32_t nsec = rd16(f, fh + 2);
    uint32_t opt_size = rd16(f, fh + 16);
    pe.file_ch = rd16(f, fh + 18);
    uint32_t oh = fh + 20;
    uint32_t magic = rd16(f, oh);
    if (magic == 0x20B || machine == 0x8664)
        refuse("not PE32 i386: this is a 64-bit (PE32+, machine 0x%04x) image", machine);
    if (machine != 0x14C) refuse("not PE32 i386: machine type 0x%04x", machine);
    if (magic != 0x10B) refuse("not PE32 i386: optional header magic 0x%04x", magic);
    if (pe.file_ch & 0x2000) refuse("input is a DLL, only executables can be packed");
    if (!(pe.file_ch & 0x0002)) refuse("input is not marked as an executable image");
    if (opt_size < 96) refuse("truncated or malformed PE (optional header of %u bytes)", opt_size);
    pe.linker_ver = rd16(f, oh + 2);
    pe.entry = rd32(f, oh + 16);
    pe.base = rd32(f, oh + 28);
    pe.sec_align = rd32(f, oh + 32);
    pe.file_align = rd32(f, oh + 36);
    pe.os_ver = rd32(f, oh + 40);
    pe.img_ver = rd32(f, oh + 44);
    pe.sub_ver = rd32(f, oh + 48);
    pe.size_image = rd32(f, oh + 56);
    pe.size_headers = rd32(f, oh + 60);
    pe.subsystem = rd16(f, oh + 68);
    pe.dll_ch = rd16(f, oh + 70);
    pe.stack_res = rd32(f, oh + 72);
    pe.stack_com = rd32(f, oh + 76);
    pe.heap_res = rd32(f, oh + 80);
    pe.heap_com = rd32(f, oh + 84);
    uint32_t ndir = rd32(f, oh + 92);
    if (ndir > 16) ndir = 16;
    if (96 + 8 * ndir > opt_size) refuse("truncated or malformed PE (data directories)");
    for (uint32_t i = 0; i < ndir; i++) {
        pe.dir_rva[i] = rd32(f, oh + 96 + 8 * i);
        pe.dir_size[i] = rd32(f, oh + 100 + 8 * i);
    }
    if (pe.sec_align != 0x1000) refuse("unsupported SectionAlignment 0x%x (need 0x1000)", pe.sec_align);
    // (pefile flags sections over 256 MB; the model memory comes on top)
    if (pe.size_image == 0 || pe.size_image > (192u << 20))
        refuse("image too large: SizeOfImage 0x%x (at most 192 MB)", pe.size_image);
    if (pe.base % 0x10000) refuse("ImageBase 0x%x is not a multiple of 64 KB", pe.base);
    if (pe.dir_size[0] && pe.dir_rva[0]) refuse("input has exports; exports cannot be packed");
    if (pe.dir_rva[9] && pe.dir_size[9]) refuse("input has a TLS directory (TLS callbacks are not supported)");
    if (pe.dir_rva[14] && pe.dir_size[14]) refuse("input is a .NET (CLR) image");
    if (pe.dir_rva[13] && pe.dir_size[13]) refuse("input has delay-load imports (not supported)");
    if (pe.dir_rva[5] && pe.dir_size[5]) {
        if (pe.dll_ch & 0x0040)
            refuse("relocations needed: image is DYNAMIC_BASE with a relocation table; "
                   "link with -Wl,--disable-dynamicbase");
        pe.notes.push_back("relocation table dropped (the image keeps its preferred base)");
    }
    if (pe.dir_rva[2] && pe.dir_size[2])
        pe.notes.push_back("resources are compressed: runtime FindResource works, icon/manifest are lost");
    if (pe.dir_rva[10] && pe.dir_size[10]) pe.notes.push_back("load config directory dropped");

    // sections
    uint32_t st = oh + opt_size;
    if (nsec == 0 || nsec > 96) refuse("malformed PE: %u sections", nsec);
    uint32_t expect = 0;
    for (uint32_t i = 0; i < nsec; i++) {
        uint32_t o = st + 40 * i;
        Section s;
        if (o + 40 > f.size()) refuse("truncated or malformed PE (section table)");
        char nm[9] = {};
        memcpy(nm, &f[o], 8);
        s.name = nm;
        s.vsize = rd32(f, o + 8);
        s.rva = rd32(f, o + 12);
        s.rawsize = rd32(f, o + 16);
        s.rawptr = rd32(f, o + 20);
        s.ch = rd32(f, o + 36);
        if (!s.vsize) s.vsize = s.rawsize;
        if (s.rva % 0x1000) refuse("malformed PE: section %s not page aligned", nm);
        if (expect && s.rva != expect) refuse("malformed PE: section %s is not contiguous", nm);
        if ((uint64_t)s.rva + s.vsize > pe.size_image)
            refuse("malformed PE: section %s beyond SizeOfImage", nm);
        if (s.rawsize && ((uint64_t)s.rawptr + std::min(s.rawsize, align(s.vsize, pe.file_align ? pe.file_align : 1)) > f.size()))
            refuse("truncated file: section %s data lies beyond the end of the file", nm);
        expect = s.rva + align(s.vsize, 0x1000);
        pe.secs.push_back(s);
    }
    if (pe.secs[0].rva < 0x1000) refuse("malformed PE: first section at RVA 0x%x", pe.secs[0].rva);
    if (pe.size_headers > pe.secs[0].rva || pe.size_headers > f.size())
        refuse("malformed PE: SizeOfHeaders 0x%x", pe.size_headers);
    pe.img.assign(pe.size_image, 0);
    memcpy(pe.img.data(), f.data(), pe.size_headers);
    for (auto &s : pe.secs) {
        uint32_t n = std::min(s.rawsize, s.vsize);
        if (n) memcpy(&pe.img[s.rva], &f[s.rawptr], n);
    }
    bool ep_ok = false;
    for (auto &s : pe.secs)
        if (pe.entry >= s.rva && pe.entry < s.rva + s.vsize && (s.ch & 0x20000020)) ep_ok = true;
    if (!ep_ok) refuse("entry point 0x%x is not in a code section", pe.entry);

    // imports
    const Bytes &im = pe.img;
    auto istr = [&](uint32_t rva, const char *what) {
        std::string s;
        if (rva >= im.size()) refuse("malformed import table (%s name at RVA 0x%x)", what, rva);
        for (uint32_t i = rva; i < im.size() && im[i]; i++) {
            s += (char)im[i];
            if (s.size() > 512) refuse("malformed import table (%s name too long)", what);
        }
        return s;
    };
    std::vector<std::pair<uint32_t, uint32_t>> zero;  // ranges of import structures
    if (pe.dir_rva[1] && pe.dir_size[1]) {
        uint32_t d = pe.dir_rva[1];
        for (;; d += 20) {
            if (d + 20 > im.size()) refuse("malformed import table (descriptors)");
            uint32_t oft = rd32(im, d), name = rd32(im, d + 12), ft = rd32(im, d + 16);
            if (!oft && !name && !ft) break;
            Import imp;
            imp.dll = istr(name, "DLL");
            if (imp.dll.empty()) refuse("malformed import table (empty DLL name)");
            zero.push_back({name, (uint32_t)imp.dll.size() + 1});
            imp.iat_rva = ft;
            uint32_t th = oft ? oft : ft;
            uint32_t k = 0;
            for (;; k++) {
                uint32_t e = rd32(im, th + 4 * k);
                if (!e) break;
                if (k > 65536) refuse("malformed import table (thunk list)");
                if (e & 0x80000000u) {
                    uint32_t ord = e & 0xFFFF;
                    if ((e & 0x7FFF0000u) || ord == 0)
                        refuse("import by ordinal it cannot resolve: %s #0x%x", imp.dll.c_str(), e);
                    std::string s = "\x01";
                    s += (char)(ord & 0xFF);
                    s += (char)(ord >> 8);
                    imp.names.push_back(s);
                } else {
                    std::string s = istr(e + 2, "function");
                    if (s.empty() || s[0] == 1) refuse("malformed import table (bad function name)");
                    imp.names.push_back(s);
                    zero.push_back({e, (uint32_t)s.size() + 3});
                }
            }
            if (oft) zero.push_back({oft, 4 * (k + 1)});
            zero.push_back({ft, 4 * (k + 1)});
            if ((uint64_t)ft + 4 * (k + 1) > im.size()) refuse("malformed import table (IAT)");
            pe.imports.push_back(imp);
        }
        zero.push_back({pe.dir_rva[1], d + 20 - pe.dir_rva[1]});
    }
    // the image is never relocated: its relocation table is dead weight too
    if (pe.dir_rva[5] && pe.dir_size[5]) zero.push_back({pe.dir_rva[5], pe.dir_size[5]});
    // The stub rebuilds every IAT from the name list: the original import
    // structures would be dead weight in the compressed image.
    for (auto &z : zero)
        for (uint32_t i = z.first; i < z.first + z.second && i < pe.img.size(); i++) pe.img[i] = 0;
    return pe;
}

// ------------------------------------------------------------------ the stub
struct Stub {
    Bytes flat;                   // nasm flat binary, position-independent
    uint32_t entry = 0;           // offset in flat
    uint32_t params = 0;          // offset of the parameter block (its magic) in flat
};

// ------------------------------------------------------------------ map file
struct Sym {
    uint32_t addr, size;
    std::string name;
};

// ".text$_Z3fooi /path/obj.o" -> ".text foo(int) (obj.o)"; other labels unchanged
std::string pretty_label(const std::string &l)
{
    std::string name = l, rest;
    size_t sp = l.find(' ');
    if (sp != std::string::npos) { name = l.substr(0, sp); rest = l.substr(sp + 1); }
    size_t d = name.find('$');
    std::string sec = d == std::string::npos ? "" : name.substr(0, d);
    std::string sym = d == std::string::npos ? name : name.substr(d + 1);
    if (sym.compare(0, 2, "_Z") == 0) {
        int st = 0;
        char *dm = abi::__cxa_demangle(sym.c_str(), nullptr, nullptr, &st);
        if (dm && st == 0) sym = dm;
        free(dm);
    } else if (d == std::string::npos) return l;
    size_t slash = rest.find_last_of('/');
    if (slash != std::string::npos) rest = rest.substr(slash + 1);
    return (sec.empty() ? "" : sec + " ") + sym + (rest.empty() ? "" : " (" + rest + ")");
}

std::vector<Sym> parse_map(const std::string &path)
{
    std::ifstream in(path);
    if (!in) refuse("cannot read map file %s", path.c_str());
    std::string line;
    bool on = false;
    struct Chunk { uint32_t addr, size; std::string label; };
    std::vector<Chunk> chunks;
    std::vector<std::pair<uint32_t, std::string>> syms;
    std::string pending;  // section name on its own line (long names wrap)
    while (std::getline(in, line)) {
        if (!on) { if (line.find("Linker script and memory map") != std::string::npos) on = true; continue; }
        std::istringstream ss(line);
        std::vector<std::string> t;
        std::string w;
        while (ss >> w) t.push_back(w);
        if (t.empty()) continue;
        auto hex = [](const std::string &s, uint64_t &v) {
            if (s.size() < 3 || s[0] != '0' || s[1] != 'x') return false;
            char *e;
            v = strtoull(s.c_str() + 2, &e, 16);
            return *e == 0;
        };
        uint64_t a, b;
        if (line[0] == ' ' && t[0][0] == '.' && t.size() == 1) { pending = t[0]; continue; }
        if (line[0] == ' ' && t.size() >= 3 && t[0][0] == '.' && hex(t[1], a) && hex(t[2], b)) {
            if (b && t.size() >= 4) chunks.push_back({(uint32_t)a, (uint32_t)b, t[0] + " " + t[3]});
            pending.clear();
            continue;
        }
        if (line[0] == ' ' && !pending.empty() && t.size() >= 3 && hex(t[0], a) && hex(t[1], b)) {
            if (b) chunks.push_back({(uint32_t)a, (uint32_t)b, pending + " " + t[2]});
            pending.clear();
            continue;
        }
        pending.clear();
        if (line[0] == ' ' && t.size() == 2 && hex(t[0], a) && !hex(t[1], b) && t[1].find('=') == std::string::npos &&
            t[1] != "." && t[1].find('(') == std::string::npos)
            syms.push_back({(uint32_t)a, t[1]});
    }
    std::sort(chunks.begin(), chunks.end(), [](const Chunk &x, const Chunk &y) { return x.addr < y.addr; });
    std::sort(syms.begin(), syms.end());
    std::vector<Sym> out;
    size_t si = 0;
    for (auto &c : chunks) {
        uint32_t e = c.addr + c.size, cur = c.addr;
        std::string label = c.label;
        while (si < syms.size() && syms[si].first < c.addr) si++;
        while (si < syms.size() && syms[si].first < e) {
            if (syms[si].first > cur) out.push_back({cur, syms[si].first - cur, label});
            cur = std::max(cur, syms[si].first);
            label = syms[si].second;
            si++;
        }
        if (e > cur) out.push_back({cur, e - cur, label});
    }
    return out;
}

// ------------------------------------------------------------------ helpers
double now_s()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string shell_quote(const std::string &s)
{
    std::string r = "'";
    for (char c : s) {
        if (c == '\'') r += "'\\''";
        else r += c;
    }
    return r + "'";
}

// bytes of `xz --format=raw --x86 --lzma1=preset=9e` of a file, -1 if xz is missing
long xz_size(const std::string &path)
{
    std::string cmd = "xz --format=raw --x86 --lzma1=preset=9e -c -- " + shell_quote(path) + " 2>/dev/null";
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    long n = 0;
    char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) n += (long)k;
    int rc = pclose(p);
    if (rc != 0) return -1;
    return n;
}

struct Options {
    std::string in, out, map, report;
    bool model_only = false, x86 = false, fast = false, verbose = false;
    double search = -1;
};

[[noreturn]] void usage()
{
    fprintf(stderr,
            "usage: pack IN.exe -o OUT.exe [--map FILE.map] [--report FILE] [--fast] [--search SECONDS]\n"
            "       pack --model-only FILE [--x86] [--fast] [--search SECONDS]\n");
    exit(1);
}

std::vector<pk::Part> search_parts(const Bytes &stream, const std::vector<std::pair<uint32_t, bool>> &plens,
                                   uint32_t tbits, double budget, bool verbose)
{
    std::vector<pk::Part> parts;
    uint32_t total = 0, start = 0;
    for (auto &p : plens) total += p.first;
    for (auto &p : plens) {
        pk::Part part;
        part.len = p.first;
        part.cfg = pk::default_cfg(p.second);
        double share = total ? budget * p.first / total : 0;
        // search with a smaller table: faster, and the choices carry over
        if (budget > 0)
            part.cfg = pk::search(stream.data(), start, p.first, part.cfg, std::min(tbits, 21u), share, verbose);
        parts.push_back(part);
        start += p.first;
    }
    return parts;
}

int model_only(const Options &o)
{
    Bytes data;
    if (!read_file(o.in, data)) refuse("cannot read %s", o.in.c_str());
    if (data.size() > (64u << 20)) refuse("file too large for --model-only (> 64 MB)");
    double t0 = now_s();
    Bytes stream = data;
    if (o.x86) pk_x86(stream.data(), (uint32_t)stream.size(), 0, (uint32_t)stream.size(), 0);
    uint32_t n = (uint32_t)stream.size();
    uint32_t tbits = pk::choose_tbits(n);
    double budget = o.fast ? 0 : (o.search >= 0 ? o.search : 10);
    auto parts = search_parts(stream, {{n, o.x86}}, tbits, budget, o.verbose);
    Bytes comp = pk::encode(stream.data(), parts, tbits);
    double t1 = now_s();
    Bytes back = pk::decode(comp.data(), comp.size(), parts, tbits);
    double t2 = now_s();
    if (o.x86) pk_x86(back.data(), (uint32_t)back.size(), 0, (uint32_t)back.size(), 1);
    if (back != data) {
        fprintf(stderr, "pack: round trip FAILED for %s\n", o.in.c_str());
        return 2;
    }
    size_t cfgb = pk::cfg_bytes(parts[0].cfg).size();
    printf("%s: original %zu bytes, compressed %zu bytes (+%zu bytes model config), round trip ok; "
           "pack %.2fs, depack %.2fs\n",
           o.in.c_str(), data.size(), comp.size(), cfgb, t1 - t0, t2 - t1);
    return 0;
}

uint32_t section_protect(uint32_t ch)
{
    bool x = ch & 0x20000000, w = ch & 0x80000000u, r = ch & 0x40000000;
    if (x) return w ? 0x40 : (r ? 0x20 : 0x10);
    if (w) return 0x04;
    return r ? 0x02 : 0x01;
}

int pack_exe(const Options &o)
{
    double t0 = now_s();
    Bytes file;
    if (!read_file(o.in, file)) refuse("cannot read %s", o.in.c_str());
    PE pe = parse_pe(file);
    // stage 2 (stage2.asm): flat and position-independent like stage 1; its
    // parameter block follows 'PKST': stream, model memory, stage 1's block,
    // then the tables pack copies from model.h (pk_op1, pk_op2, squash knots)
    Stub stub;
    stub.flat.assign(pack_stub_bin, pack_stub_bin + sizeof pack_stub_bin);
    for (size_t i = 0; i + 16 + 128 + 64 + 66 <= stub.flat.size(); i += 4)
        if (rd32(stub.flat, i) == 0x54534B50u) { stub.params = (uint32_t)i; break; }
    if (!stub.params) throw std::runtime_error("stage 2: parameter block not found");
    Stub stage1;  // stage 1: flat and position-independent, parameters after 'PKS1'
    stage1.flat.assign(pack_stage1_bin, pack_stage1_bin + sizeof pack_stage1_bin);
    for (size_t i = 0; i + 32 <= stage1.flat.size(); i += 4)
        if (rd32(stage1.flat, i) == 0x31534B50u) { stage1.params = (uint32_t)i; break; }
    if (!stage1.params) throw std::runtime_error("stage 1: parameter block not found");
    // stage 2 takes the IAT pointer and these strings from stage 1's block
    if (stage1.flat.size() < stage1.params + 32 + 28 ||
        memcmp(&stage1.flat[stage1.params + 32], "kernel32.dll\0VirtualProtect\0", 28))
        throw std::runtime_error("stage 1: parameter block layout");

    // ---- the stream: code part (x86-filtered), data part, import names
    struct Seg { uint32_t rva, len; bool code; };
    std::vector<Seg> segs;
    Bytes code, data;
    for (auto &s : pe.secs) {
        uint32_t n = std::min(s.rawsize, s.vsize);
        uint32_t full = n;
        while (n && pe.img[s.rva + n - 1] == 0) n--;
        if (!n) continue;
        n = std::min(align(n, 4), full);  // keep the stream dword-aligned like the image
        bool isx = (s.ch & 0x20000020) != 0;
        segs.push_back({s.rva, n, isx});
    }
    std::stable_sort(segs.begin(), segs.end(), [](const Seg &a, const Seg &b) { return a.code > b.code; });
    for (auto &s : segs) {
        Bytes b(pe.img.begin() + s.rva, pe.img.begin() + s.rva + s.len);
        if (s.code) {
            pk_x86(b.data(), s.len, s.rva, pe.size_image, 0);
            code.insert(code.end(), b.begin(), b.end());
        } else data.insert(data.end(), b.begin(), b.end());
    }
    Bytes names;
    for (auto &im : pe.imports) {
        put32(names, pe.base + im.iat_rva);
        names.insert(names.end(), im.dll.begin(), im.dll.end());
        names.push_back(0);
        for (auto &n : im.names) {
            names.insert(names.end(), n.begin(), n.end());
            if (n[0] != 1) names.push_back(0);
        }
        names.push_back(0);
    }
    put32(names, 0);
    // segment and protection tables lead the stream: compressed, not raw
    Bytes tbl;
    for (auto &s : segs) {
        put32(tbl, pe.base + s.rva);
        put32(tbl, s.len);
        put32(tbl, s.code ? 1 : 0);
    }
    for (auto &s : pe.secs) {
        put32(tbl, pe.base + s.rva);
        put32(tbl, s.vsize);
        put32(tbl, section_protect(s.ch));
    }
    const uint32_t T = (uint32_t)tbl.size();
    Bytes stream = tbl;
    stream.insert(stream.end(), code.begin(), code.end());
    stream.insert(stream.end(), data.begin(), data.end());
    stream.insert(stream.end(), names.begin(), names.end());
    uint32_t total = (uint32_t)stream.size();
    std::vector<std::pair<uint32_t, bool>> plens;
    if (!code.empty()) {
        plens.push_back({T + (uint32_t)code.size(), true});
        plens.push_back({(uint32_t)(data.size() + names.size()), false});
    } else plens.push_back({T + (uint32_t)(data.size() + names.size()), false});
    uint32_t tbits = pk::choose_tbits(total);
    double budget = o.fast ? 0 : (o.search >= 0 ? o.search : 20);
    auto parts = search_parts(stream, plens, tbits, budget, o.verbose);
    std::vector<float> cost;
    Bytes comp = pk::encode(stream.data(), parts, tbits, &cost);
    double t_pack = now_s() - t0;

    // ---- verify with the decoder (same source as the stub)
    double t1 = now_s();
    Bytes back = pk::decode(comp.data(), comp.size(), parts, tbits);
    double t_depack = now_s() - t1;
    if (back != stream) throw std::runtime_error("internal error: decoded stream differs");
    {
        uint32_t p = T;
        for (auto &s : segs) {
            Bytes b(back.begin() + p, back.begin() + p + s.len);
            if (s.code) pk_x86(b.data(), s.len, s.rva, pe.size_image, 1);
            if (memcmp(b.data(), &pe.img[s.rva], s.len)) throw std::runtime_error("internal error: x86 filter mismatch");
            p += s.len;
        }
    }

    // ---- layout
    const uint32_t FA = 0x200, SA = 0x1000;
    uint32_t first_rva = pe.secs[0].rva;
    // section table: .pack, merged original classes, .bss
    struct OSec { std::string name; uint32_t rva, vsize, ch; };
    std::vector<OSec> orig;
    for (auto &s : pe.secs) {
        bool isx = (s.ch & 0x20000020) != 0;
        uint32_t vs = align(s.vsize, SA);
        if (!orig.empty() && ((orig.back().ch & 0x20000000) != 0) == isx) orig.back().vsize += vs;
        else orig.push_back({isx ? ".text" : ".data", s.rva, vs, isx ? 0x60000020u : 0xC0000080u});
    }
    uint32_t nsec_out = (uint32_t)orig.size() + 2;
    uint32_t hdr_size = align(0x40 + 4 + 20 + 224 + 40 * nsec_out, FA);

    // .pack raw: stage 1 | import table | stage 2 + metadata (compressed) | stream
    // .bss: stage 2 (runs there) | stage-1 counters | model memory + history
    Bytes pack = stage1.flat;
    while (pack.size() % 4) pack.push_back(0);
    uint32_t imp_off = (uint32_t)pack.size();
    // descriptor[2] | ILT[3] | IAT[3] | hint/names (the DLL name is in stage 1)
    uint32_t ilt_off = imp_off + 40, iat_off = ilt_off + 12, hn_off = iat_off + 12;
    const char *fn1 = "GetModuleHandleA", *fn2 = "GetProcAddress";
    uint32_t hn1 = hn_off, hn2 = hn1 + align(2 + (uint32_t)strlen(fn1) + 1, 2);
    // the DLL name is stage 1's "kernel32.dll" (checked above)
    uint32_t dll_off = stage1.params + 32;
    uint32_t imp_end = hn2 + 2 + (uint32_t)strlen(fn2) + 1;
    pack.resize(imp_end, 0);  // stage 2 follows, read bytewise
    auto prva = [](uint32_t off) { return 0x1000 + off; };
    wr32(pack, imp_off + 0, prva(ilt_off));
    wr32(pack, imp_off + 12, prva(dll_off));
    wr32(pack, imp_off + 16, prva(iat_off));
    wr32(pack, ilt_off, prva(hn1));
    wr32(pack, ilt_off + 4, prva(hn2));
    wr32(pack, iat_off, prva(hn1));
    wr32(pack, iat_off + 4, prva(hn2));
    memcpy(&pack[hn1 + 2], fn1, strlen(fn1));
    memcpy(&pack[hn2 + 2], fn2, strlen(fn2));
    // metadata: appended to stage 2 (compressed with it by stage 1, read by
    // stage2.asm at p_meta): oep, base, size, tbits, origbase, N, nparts,
    // nseg, nprot, clen, then { len, cfg } per part
    Bytes meta;
    uint32_t nprot = (uint32_t)pe.secs.size();
    put32(meta, pe.base + pe.entry);
    put32(meta, pe.base + first_rva);
    put32(meta, pe.size_image - first_rva);
    put32(meta, tbits);
    put32(meta, pe.base);
    put32(meta, pe.size_image);
    put32(meta, (uint32_t)parts.size());
    put32(meta, (uint32_t)segs.size());
    put32(meta, nprot);
    put32(meta, (uint32_t)comp.size());
    for (auto &p : parts) {
        put32(meta, p.len);
        Bytes c = pk::cfg_bytes(p.cfg);
        meta.insert(meta.end(), c.begin(), c.end());
    }
    Bytes s2 = stub.flat;
    s2.insert(s2.end(), meta.begin(), meta.end());
    uint32_t s2_off = (uint32_t)pack.size();
    // D must be known before stage 2 is relocated and compressed: budget its raw size
    uint32_t s2_max = (uint32_t)s2.size() + (uint32_t)s2.size() / 8 + 64;
    uint32_t pack_raw_est = s2_off + s2_max + (uint32_t)comp.size() + 64 * 16 + 256;
    uint32_t D = std::max<uint32_t>(0x10000, align(0x1000 + align(pack_raw_est, SA) > first_rva
                                                       ? 0x1000 + align(pack_raw_est, SA) - first_rva : 0,
                                                   0x10000));
    if (pe.base < D + 0x10000)
        refuse("relocations needed: ImageBase 0x%x is too low to place the %u KB stub area below it", pe.base,
               D >> 10);
    uint32_t nb = pe.base - D;
    uint32_t mem_rva = D + align(pe.size_image, SA);
    uint32_t s2_va = nb + mem_rva;
    uint32_t tab_va = s2_va + align((uint32_t)s2.size(), SA);
    uint32_t model_va = tab_va + align(PK_S1_ENTRIES * 2, SA);
    uint32_t mem_size = align((model_va - s2_va) + pk::mem_size(tbits, total), SA);
    uint32_t size_image = mem_rva + mem_size;
    if ((uint64_t)nb + size_image > 0x7FFF0000ull) refuse("image too large: packed image would exceed 2 GB");

    // stage 2: fill its parameters (position-independent: no fixups), compress
    memcpy(&s2[stub.params + 16], pk_op1, sizeof pk_op1);
    memcpy(&s2[stub.params + 16 + 128], pk_op2, sizeof pk_op2);
    for (int k = 0; k <= 32; k++) wr16(s2, stub.params + 16 + 128 + 64 + 2 * k, (uint16_t)pk_squash((k - 16) * 128));
    wr32(s2, stub.params + 8, model_va);
    // stage 1's parameter block (stage 2 reads the IAT pointer and the two
    // strings there: stage1.asm keeps p_iat at +20, "kernel32.dll" at +28,
    // "VirtualProtect" right after it)
    wr32(s2, stub.params + 12, nb + 0x1000 + stage1.params + 4);
    // the blob (the compressed stream) follows stage 2; its address depends on the compressed size of
    // stage 2, which depends on that address: iterate until it is stable
    Bytes s2c;
    uint32_t blob_off = s2_off;
    for (int it = 0; it < 8; it++) {
        wr32(s2, stub.params + 4, nb + 0x1000 + blob_off);
        PkEnc e;
        Bytes buf(s2.size() * 2 + 64);
        pk_enc_init(&e, buf.data(), (uint32_t)buf.size());
        std::vector<uint16_t> t(PK_S1_ENTRIES, 0);
        uint32_t c1 = 0;
        for (uint8_t c : s2) {
            uint32_t c0 = 1;
            for (int j = 7; j >= 0; j--) {
                int y = c >> j & 1;
                uint32_t ctx = c1 << 8 | c0;
                pk_enc_bit(&e, pk_s1_p(t.data(), ctx), y);
                pk_s1_update(t.data(), ctx, y);
                c0 = c0 << 1 | (uint32_t)y;
            }
            c1 = c;
        }
        pk_enc_flush(&e);
        buf.resize(e.len);
        uint32_t nb_off = s2_off + (uint32_t)buf.size();  // the stream is read bytewise
        s2c = buf;
        if (nb_off <= blob_off) break;  // fits: pad up to blob_off
        blob_off = nb_off;
        if (it == 7) throw std::runtime_error("internal error: stage 2 layout does not settle");
    }
    {   // verify stage 2 with the same decoder stage 1 runs
        PkDec d;
        pk_dec_init(&d, s2c.data(), (uint32_t)s2c.size());
        std::vector<uint16_t> t(PK_S1_ENTRIES, 0);
        uint32_t c1 = 0;
        for (size_t i = 0; i < s2.size(); i++) {
            uint32_t c0 = 1;
            while (c0 < 256) {
                uint32_t ctx = c1 << 8 | c0;
                int y = pk_dec_bit(&d, pk_s1_p(t.data(), ctx));
                pk_s1_update(t.data(), ctx, y);
                c0 = c0 << 1 | (uint32_t)y;
            }
            if ((uint8_t)c0 != s2[i]) throw std::runtime_error("internal error: stage 2 round trip");
            c1 = c0 & 255;
        }
    }
    if (s2c.size() > s2_max) throw std::runtime_error("internal error: stage 2 estimate");
    pack.insert(pack.end(), s2c.begin(), s2c.end());
    if (pack.size() > blob_off) throw std::runtime_error("internal error: blob offset");
    pack.resize(blob_off, 0);

    pack.insert(pack.end(), comp.begin(), comp.end());
    if (pack.size() > pack_raw_est) throw std::runtime_error("internal error: layout estimate");
    uint32_t pack_raw = align((uint32_t)pack.size(), FA);
    uint32_t pack_used = (uint32_t)pack.size();
    pack.resize(pack_raw, 0);

    // stage 1 runs at nb + 0x1000 (position-independent: no fixups)
    wr32(pack, stage1.params + 4, nb + 0x1000 + s2_off);
    wr32(pack, stage1.params + 8, (uint32_t)s2c.size());
    wr32(pack, stage1.params + 12, s2_va);
    wr32(pack, stage1.params + 16, (uint32_t)s2.size());
    wr32(pack, stage1.params + 20, tab_va);
    wr32(pack, stage1.params + 24, nb + 0x1000 + iat_off);
    wr32(pack, stage1.params + 28, s2_va + stub.entry);

    // ---- headers
    Bytes out(hdr_size, 0);
    out[0] = 'M'; out[1] = 'Z';
    wr32(out, 0x3C, 0x40);
    wr32(out, 0x40, 0x00004550);
    uint32_t fh = 0x44, oh = fh + 20;
    wr16(out, fh, 0x14C);
    wr16(out, fh + 2, nsec_out);
    wr16(out, fh + 16, 224);
    // RELOCS_STRIPPED | EXECUTABLE_IMAGE | 32BIT_MACHINE (+ LARGE_ADDRESS_AWARE if the input had it)
    wr16(out, fh + 18, 0x0103 | (pe.file_ch & 0x0020));
    wr16(out, oh, 0x10B);
    wr16(out, oh + 2, pe.linker_ver);
    wr32(out, oh + 4, pack_raw);                                   // SizeOfCode
    wr32(out, oh + 8, 0);                                          // SizeOfInitializedData
    wr32(out, oh + 12, size_image - 0x1000 - pack_raw);            // SizeOfUninitializedData (approx)
    wr32(out, oh + 16, 0x1000 + stage1.entry);
    wr32(out, oh + 20, 0x1000);                                    // BaseOfCode
    wr32(out, oh + 24, D + first_rva);                             // BaseOfData
    wr32(out, oh + 28, nb);
    wr32(out, oh + 32, SA);
    wr32(out, oh + 36, FA);
    wr32(out, oh + 40, pe.os_ver);
    wr32(out, oh + 44, pe.img_ver);
    wr32(out, oh + 48, pe.sub_ver);
    wr32(out, oh + 56, size_image);
    wr32(out, oh + 60, hdr_size);
    wr16(out, oh + 68, pe.subsystem);
    // no ASLR (fixed base), no forced integrity; NX_COMPAT and the rest are kept
    wr16(out, oh + 70, pe.dll_ch & ~0x00E0u);
    wr32(out, oh + 72, pe.stack_res);
    wr32(out, oh + 76, pe.stack_com);
    wr32(out, oh + 80, pe.heap_res);
    wr32(out, oh + 84, pe.heap_com);
    wr32(out, oh + 92, 16);
    uint32_t dd = oh + 96;
    wr32(out, dd + 8 * 1, prva(imp_off));
    wr32(out, dd + 8 * 1 + 4, 40);
    if (pe.dir_rva[2] && pe.dir_size[2]) {
        wr32(out, dd + 8 * 2, D + pe.dir_rva[2]);
        wr32(out, dd + 8 * 2 + 4, pe.dir_size[2]);
    }
    wr32(out, dd + 8 * 12, prva(iat_off));
    wr32(out, dd + 8 * 12 + 4, 12);
    uint32_t st = oh + 224, si = 0;
    auto sect = [&](const char *name, uint32_t rva, uint32_t vs, uint32_t raw, uint32_t ptr, uint32_t ch) {
        uint32_t o = st + 40 * si++;
        memcpy(&out[o], name, std::min<size_t>(8, strlen(name)));
        wr32(out, o + 8, vs);
        wr32(out, o + 12, rva);
        wr32(out, o + 16, raw);
        wr32(out, o + 20, ptr);
        wr32(out, o + 36, ch);
    };
    sect(".pack", 0x1000, D + first_rva - 0x1000, pack_raw, hdr_size, 0x60000060);
    for (auto &s : orig) sect(s.name.c_str(), D + s.rva, s.vsize, 0, 0, s.ch);
    sect(".bss", mem_rva, mem_size, 0, 0, 0xC0000080);
    out.insert(out.end(), pack.begin(), pack.end());

    FILE *f = fopen(o.out.c_str(), "wb");
    if (!f || fwrite(out.data(), 1, out.size(), f) != out.size() || fclose(f) != 0)
        refuse("cannot write %s", o.out.c_str());

    // ---- report
    double tbl_bits = 0, code_bits = 0, data_bits = 0, name_bits = 0;
    for (uint32_t i = 0; i < total; i++) {
        if (i < T) tbl_bits += cost[i];
        else if (i < T + code.size()) code_bits += cost[i];
        else if (i < T + code.size() + data.size()) data_bits += cost[i];
        else name_bits += cost[i];
    }
    long xz = xz_size(o.in);
    double ratio = xz > 0 ? (double)out.size() / xz : 0;
    std::ostringstream rep;
    char line[512];
    auto P = [&](const char *fmt, ...) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(line, sizeof line, fmt, ap);
        va_end(ap);
        rep << line;
    };
    P("pack report for %s -> %s\n\n", o.in.c_str(), o.out.c_str());
    P("%-34s %10s\n", "part", "bytes");
    P("%-34s %10u\n", "headers (file)", hdr_size);
    P("%-34s %10zu\n", "stub stage 1 (raw)", stage1.flat.size());
    P("%-34s %10zu   (%zu bytes unpacked: %zu code + tables, %zu metadata)\n", "stub stage 2 (order-0/1 compressed)",
      s2c.size(), s2.size(), stub.flat.size(), meta.size());
    P("%-34s %10u\n", "kernel32 import table (raw)", imp_end - imp_off);
    P("%-34s %10.1f   (%u bytes unpacked)\n", "segment/protection table (compr.)", tbl_bits / 8, T);
    P("%-34s %10.1f   (%zu bytes unpacked)\n", "code (compressed)", code_bits / 8, code.size());
    P("%-34s %10.1f   (%zu bytes unpacked)\n", "data (compressed)", data_bits / 8, data.size());
    P("%-34s %10.1f   (%zu bytes unpacked, %zu DLLs)\n", "import names (compressed)", name_bits / 8, names.size(),
      pe.imports.size());
    P("%-34s %10zu\n", "compressed stream total", comp.size());
    P("%-34s %10u\n", "file alignment padding", pack_raw - pack_used);
    P("%-34s %10zu\n\n", "packed file", out.size());
    P("model: %u table bits, %zu parts\n", tbits, parts.size());
    for (size_t k = 0; k < parts.size(); k++) {
        const PkCfg &c = parts[k].cfg;
        P("  part %zu (%s, %u bytes): masks", k, (k == 0 && !code.empty()) ? "code" : "data", parts[k].len);
        for (int i = 0; i < c.n; i++) P(" %02X", c.mask[i]);
        P("; x86 ctx %04X; limit %u lr %u mix %u/%u match %u\n", c.xmask, c.limit, c.lr, c.mix[0],
          c.mix[1] == 0xFF ? 255 : c.mix[1], c.mml);
    }
    for (auto &n : pe.notes) P("note: %s\n", n.c_str());
    if (!o.map.empty()) {
        // cost per VA
        std::map<uint32_t, std::pair<uint32_t, uint32_t>> segmap;  // rva -> (len, stream pos)
        uint32_t p = T;
        for (auto &s : segs) { segmap[s.rva] = {s.len, p}; p += s.len; }
        auto cost_at = [&](uint32_t va) -> double {
            if (va < pe.base) return 0;
            uint32_t rva = va - pe.base;
            auto it = segmap.upper_bound(rva);
            if (it == segmap.begin()) return 0;
            --it;
            if (rva >= it->first + it->second.first) return 0;
            return cost[it->second.second + rva - it->first];
        };
        auto syms = parse_map(o.map);
        std::vector<std::pair<double, const Sym *>> v;
        for (auto &s : syms) {
            double b = 0;
            for (uint32_t i = 0; i < s.size; i++) b += cost_at(s.addr + i);
            v.push_back({b / 8, &s});
        }
        std::sort(v.begin(), v.end(), [](auto &a, auto &b) { return a.first > b.first; });
        P("\nper symbol (from %s), compressed bytes = sum of -log2 p of its bits / 8:\n", o.map.c_str());
        P("%10s %8s %6s  %-10s %s\n", "packed", "size", "bpb", "address", "symbol");
        for (auto &e : v)
            P("%10.1f %8u %6.2f  0x%08x %s\n", e.first, e.second->size, e.second->size ? e.first * 8 / e.second->size : 0.0,
              e.second->addr, pretty_label(e.second->name).c_str());
    }
    char head[512];
    if (xz > 0)
        snprintf(head, sizeof head,
                 "pack: %s: packed %zu bytes, unpacked %zu bytes; xz raw x86 lzma1 9e %ld bytes; ratio %.3f; "
                 "stub %zu bytes; pack %.2fs, depack %.2fs\n",
                 o.out.c_str(), out.size(), file.size(), xz, ratio, stage1.flat.size() + s2c.size(), t_pack, t_depack);
    else
        snprintf(head, sizeof head,
                 "pack: %s: packed %zu bytes, unpacked %zu bytes; xz not found; stub %zu bytes; pack %.2fs, "
                 "depack %.2fs\n",
                 o.out.c_str(), out.size(), file.size(), stage1.flat.size() + s2c.size(), t_pack, t_depack);
    fputs(head, stdout);
    if (!o.report.empty()) {
        std::ofstream r(o.report);
        r << head << "\n" << rep.str();
        if (!r) refuse("cannot write %s", o.report.c_str());
    }
    if (o.verbose) fputs(rep.str().c_str(), stderr);
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) usage();
            return argv[++i];
        };
        if (a == "-o") o.out = next();
        else if (a == "--map") o.map = next();
        else if (a == "--report") o.report = next();
        else if (a == "--model-only") { o.model_only = true; o.in = next(); }
        else if (a == "--x86") o.x86 = true;
        else if (a == "--fast") o.fast = true;
        else if (a == "-v" || a == "--verbose") o.verbose = true;
        else if (a == "--search") o.search = atof(next().c_str());
        else if (!a.empty() && a[0] == '-') usage();
        else if (o.in.empty()) o.in = a;
        else usage();
    }
    if (o.in.empty() || (!o.model_only && o.out.empty())) usage();
    try {
        return o.model_only ? model_only(o) : pack_exe(o);
    } catch (const Refuse &e) {
        fprintf(stderr, "pack: %s: %s\n", o.in.c_str(), e.what());
        return 1;
    } catch (const std::exception &e) {
        fprintf(stderr, "pack: %s: %s\n", o.in.c_str(), e.what());
        return 2;
    }
}
