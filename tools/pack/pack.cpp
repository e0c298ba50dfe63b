// pack - executable packer for the intro (32-bit PE, no relocations).
//
//   pack IN.exe -o OUT.exe [--map FILE.map] [--report FILE] [--json FILE] [--search EVALS] [-v]
//   pack --model-only FILE [--x86] [--search EVALS]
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
//   .bss     RW   stage 2 runs here | stage-1 counters (the model memory is allocated
//                 by stage 2 and freed before the original entry point)
// Start-up: stage 1 VirtualProtects and decodes stage 2, which makes the
// original range RWX, decodes the stream, copies the segments, undoes the x86
// filter, fills the IATs, sets every original section's own protection and
// returns the entry point; stage 1 restores the loader's registers and
// returns into it.
//
// The stream: [segment/protection table][code sections, x86-filtered]
// [data sections][import name list], coded as two parts (code, data) with a
// config each that the search picks at pack time (model.h, codec.h).
//
// pack_exe runs the stages in order: read the PE (pe.cpp) -> build the
// streams -> model search and coding (+ verification) -> layout of the
// output -> headers -> report (text and JSON).
#include "codec.h"
#include "map_file.h"
#include "pack_stage1.h"
#include "pack_stage2.h"
#include "output.h"
#include "pe.h"

#include <lzma.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <future>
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

namespace pack {
namespace {

constexpr uint32_t FILE_ALIGN = 0x200;
constexpr uint32_t SECTION_ALIGN = 0x1000;
constexpr uint32_t STAGE2_MAGIC = 0x54534B50u; // 'PKST'
constexpr uint32_t STAGE1_MAGIC = 0x31534B50u; // 'PKS1'

// The headers' 512 bytes hold more than headers (the loader reads only e_magic and e_lfanew
// of the DOS header, and the rest of the page after the section table is free):
//   0x000 'MZ' | 0x002 hint/name GetModuleHandleA | 0x016 hint/name GetProcAddress
//   0x03C e_lfanew | 0x040 PE header, optional header (16 directories)
//   0x138 section table: .pack (RX: stage 1, exports, stage 2, stream), .data (RW, no file
//         data: the original image and stage 2's .bss; stage 2 sets the original sections'
//         own protections)
//   0x188 IAT [GetModuleHandleA, GetProcAddress, 0] (no ILT: the loader reads the names
//         through the IAT) | 0x194 import descriptor + null descriptor
//   0x1BC stage 1's parameter block (stage1.asm PARAMS_RVA) + "kernel32.dll\0VirtualProtect\0"
constexpr uint32_t HDR_SIZE = 0x200;
constexpr uint32_t HDR_HINT1 = 0x02, HDR_HINT2 = 0x16;
constexpr uint32_t HDR_PE = 0x40;
constexpr uint32_t HDR_SECTIONS = HDR_PE + 4 + 20 + 224;
constexpr uint32_t HDR_NSEC = 2;
constexpr uint32_t HDR_IAT = HDR_SECTIONS + 40 * HDR_NSEC;
constexpr uint32_t HDR_IMPORT = HDR_IAT + 12;
constexpr uint32_t HDR_PARAMS = HDR_IMPORT + 40;
constexpr uint32_t HDR_STRINGS = HDR_PARAMS + 28; // "kernel32.dll\0VirtualProtect\0"
static_assert(HDR_HINT2 + 2 + 15 <= 0x3C, "hint/name entries overlap e_lfanew");
static_assert(HDR_STRINGS + 28 <= HDR_SIZE, "the headers' slack is full");

// The whole input; refuses a folder, an unreadable or an oversized file with the reason.
Bytes read_input(const std::string& path)
{
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        refuse("cannot read %s: is a directory", path.c_str());
    FILE* f = fopen(path.c_str(), "rb");
    if (!f) refuse("cannot read %s: %s", path.c_str(), strerror(errno));
    Bytes out;
    uint8_t buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
        out.insert(out.end(), buf, buf + n);
        if (out.size() > (256u << 20)) {
            fclose(f);
            refuse("input file too large (> 256 MB)");
        }
    }
    bool failed = ferror(f);
    int err = errno;
    fclose(f);
    if (failed) refuse("cannot read %s: %s", path.c_str(), strerror(err));
    return out;
}

double now_s()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Raw LZMA (x86 BCJ filter + LZMA1 at preset 9e, as `xz --format=raw --x86
// --lzma1=preset=9e`) of the input, the best over a grid of literal context and position
// bits: the yardstick the report compares the packer's stream with. The grid (lp 0, lc 0-4,
// pb 0-2) holds the best of the full lc/lp/pb space on both intro exes (measured: within
// 0 bytes of all 75 combinations) at a fifth of the time.
struct LzmaFigures {
    long preset = -1; // preset 9e as it is (lc 3, lp 0, pb 2)
    long best = -1;
    int lc = 3, lp = 0, pb = 2;
};

LzmaFigures raw_lzma(const Bytes& data)
{
    LzmaFigures r;
    Bytes out(data.size() + data.size() / 2 + 4096);
    uint32_t dict = 4096;
    while (dict < data.size() && dict < (64u << 20)) dict *= 2;
    for (int lc = 0; lc <= 4; lc++)
        for (int pb = 0; pb <= 2; pb++) {
            lzma_options_lzma opt;
            if (lzma_lzma_preset(&opt, 9 | LZMA_PRESET_EXTREME)) return r;
            // the dictionary no larger than the input needs: 5 to 7 times faster, and the same
            // bytes as preset 9e's 64 MB on every input we pack (measured on both intro exes,
            // the fixtures and the stub)
            opt.dict_size = dict;
            opt.lc = lc;
            opt.lp = 0;
            opt.pb = pb;
            lzma_filter filters[3] = {
                {LZMA_FILTER_X86, nullptr}, {LZMA_FILTER_LZMA1, &opt}, {LZMA_VLI_UNKNOWN, nullptr}};
            size_t pos = 0;
            if (lzma_raw_buffer_encode(filters, nullptr, data.data(), data.size(), out.data(), &pos,
                                       out.size()) != LZMA_OK)
                return LzmaFigures();
            if (lc == 3 && pb == 2) r.preset = (long)pos;
            if (r.best < 0 || (long)pos < r.best) {
                r.best = (long)pos;
                r.lc = lc;
                r.pb = pb;
            }
        }
    return r;
}

struct Options {
    std::string in, out, map, report, json;
    bool model_only = false, x86 = false, verbose = false;
    bool unaligned = false; // --unaligned: no padding after .pack's last byte (README)
    int search = 0; // model search: codings per part (0: the default configs as they are)
};

[[noreturn]] void usage()
{
    fprintf(stderr, "usage: pack IN.exe -o OUT.exe [--map FILE.map] [--report FILE] [--json FILE] "
                    "[--search EVALS] [-v]\n"
                    "       pack --model-only FILE [--x86] [--search EVALS]\n");
    exit(1);
}

// A command-line count: all of the text, a whole number from 0 to 100000.
int parse_count(const char* option, const std::string& text)
{
    char* end = nullptr;
    errno = 0;
    long v = strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || errno == ERANGE || v < 0 || v > 100000) {
        fprintf(stderr, "pack: %s: '%s' is not a count from 0 to 100000\n", option, text.c_str());
        exit(1);
    }
    return (int)v;
}

// The config of each part: the defaults, or what `evals` codings of a deterministic
// search find. The parts are searched in parallel; each search sees only its own part (and
// the history before it), so the result does not depend on the threads' timing.
std::vector<pk::Part> search_parts(const Bytes& stream,
                                   const std::vector<std::pair<uint32_t, bool>>& plens,
                                   uint32_t tbits, int evals, bool verbose)
{
    std::vector<pk::Part> parts;
    std::vector<std::future<PkCfg>> found;
    uint32_t start = 0;
    for (auto& p : plens) {
        pk::Part part;
        part.len = p.first;
        part.cfg = pk::default_cfg(p.second);
        parts.push_back(part);
        // search with a smaller table: faster, and the choices carry over
        if (evals > 0)
            found.push_back(std::async(std::launch::async, pk::search, stream.data(), start,
                                       p.first, part.cfg, std::min(tbits, 21u), evals, verbose,
                                       nullptr));
        start += p.first;
    }
    for (size_t k = 0; k < found.size(); k++) parts[k].cfg = found[k].get();
    return parts;
}

int model_only(const Options& o)
{
    Bytes data = read_input(o.in);
    if (data.size() > (64u << 20)) refuse("file too large for --model-only (> 64 MB)");
    double t0 = now_s();
    Bytes stream = data;
    if (o.x86) pk_x86(stream.data(), (uint32_t)stream.size(), 0, (uint32_t)stream.size(), 0);
    uint32_t n = (uint32_t)stream.size();
    uint32_t tbits = pk::choose_tbits(n);
    auto parts = search_parts(stream, {{n, o.x86}}, tbits, o.search, o.verbose);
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
    printf("%s: original %zu bytes, compressed %zu bytes (+%zu bytes model config), round trip "
           "ok; pack %.2fs, depack %.2fs\n",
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

// ------------------------------------------------------------------ stubs

struct Stub {
    Bytes flat;          // nasm flat binary, position-independent
    uint32_t entry = 0;  // offset in flat
    uint32_t params = 0; // offset of the parameter block (its magic) in flat
};

struct Stubs {
    Stub stage1, stage2;
};

Stubs load_stubs()
{
    Stubs s;
    // stage 2 (stage2.asm): flat and position-independent like stage 1; its
    // parameter block follows 'PKST': stream, model memory size, stage 1's block,
    // then the tables pack copies from model.h (PK_OP1, PK_OP2, squash knots)
    s.stage2.flat.assign(pack_stub_bin, pack_stub_bin + sizeof pack_stub_bin);
    for (size_t i = 0; i + 16 + 128 + 64 + 66 <= s.stage2.flat.size(); i += 4)
        if (rd32(s.stage2.flat, i) == STAGE2_MAGIC) {
            s.stage2.params = (uint32_t)i;
            break;
        }
    if (!s.stage2.params) throw std::runtime_error("stage 2: parameter block not found");
    // stage 1: flat and position-independent; its parameter block lives in the headers
    // at the RVA its 8-byte trailer ('PKS1', RVA) names, which must be this layout's
    s.stage1.flat.assign(pack_stage1_bin, pack_stage1_bin + sizeof pack_stage1_bin);
    size_t n1 = s.stage1.flat.size();
    if (n1 < 8 || rd32(s.stage1.flat, n1 - 8) != STAGE1_MAGIC ||
        rd32(s.stage1.flat, n1 - 4) != HDR_PARAMS)
        throw std::runtime_error("stage 1: trailer (parameter block RVA) does not match pack");
    s.stage1.flat.resize(n1 - 8);
    return s;
}

// ------------------------------------------------------------------ streams

struct Segment {
    uint32_t rva, len;
    bool code;
};

// The stream the model codes: [segment/protection table][code sections,
// x86-filtered][data sections][import name list], and its parts.
struct Streams {
    uint32_t shift = 0; // resource data RVAs moved by this (the layout's D)
    Bytes img;          // the image the segments come from (resources moved)
    std::vector<Segment> segs;
    Bytes table, code, data, names;
    Bytes stream;
    std::vector<std::pair<uint32_t, bool>> part_lens; // length, is code
};

Streams build_streams(const PeImage& pe, uint32_t shift)
{
    Streams s;
    s.shift = shift;
    s.img = pe.img;
    // resource data entries hold RVAs: the packed image base is lower by the shift
    if (pe.dir_rva[2]) shift_resources(s.img, pe.dir_rva[2], shift);
    for (auto& sec : pe.secs) {
        uint32_t n = std::min(sec.rawsize, sec.vsize);
        uint32_t full = n;
        while (n && s.img[sec.rva + n - 1] == 0) n--;
        if (!n) continue;
        n = std::min(align_up(n, 4), full); // keep the stream dword-aligned like the image
        s.segs.push_back({sec.rva, n, is_code_section(sec.ch)});
    }
    std::stable_sort(s.segs.begin(), s.segs.end(),
                     [](const Segment& a, const Segment& b) { return a.code > b.code; });
    for (auto& seg : s.segs) {
        Bytes b(s.img.begin() + seg.rva, s.img.begin() + seg.rva + seg.len);
        if (seg.code) {
            pk_x86(b.data(), seg.len, seg.rva, pe.size_image, 0);
            s.code.insert(s.code.end(), b.begin(), b.end());
        } else
            s.data.insert(s.data.end(), b.begin(), b.end());
    }
    for (auto& im : pe.imports) {
        put32(s.names, pe.base + im.iat_rva);
        s.names.insert(s.names.end(), im.dll.begin(), im.dll.end());
        s.names.push_back(0);
        for (auto& n : im.names) {
            s.names.insert(s.names.end(), n.begin(), n.end());
            if (n[0] != 1) s.names.push_back(0);
        }
        s.names.push_back(0);
    }
    put32(s.names, 0);
    // segment and protection tables lead the stream: compressed, not raw
    for (auto& seg : s.segs) {
        put32(s.table, pe.base + seg.rva);
        put32(s.table, seg.len);
        put32(s.table, seg.code ? 1 : 0);
    }
    for (auto& sec : pe.secs) {
        put32(s.table, pe.base + sec.rva);
        put32(s.table, sec.vsize);
        put32(s.table, section_protect(sec.ch));
    }
    s.stream = s.table;
    s.stream.insert(s.stream.end(), s.code.begin(), s.code.end());
    s.stream.insert(s.stream.end(), s.data.begin(), s.data.end());
    s.stream.insert(s.stream.end(), s.names.begin(), s.names.end());
    uint32_t t = (uint32_t)s.table.size();
    if (!s.code.empty()) {
        s.part_lens.push_back({t + (uint32_t)s.code.size(), true});
        s.part_lens.push_back({(uint32_t)(s.data.size() + s.names.size()), false});
    } else
        s.part_lens.push_back({t + (uint32_t)(s.data.size() + s.names.size()), false});
    return s;
}

// ------------------------------------------------------------------ model

struct Coded {
    uint32_t tbits = 0;
    std::vector<pk::Part> parts;
    Bytes comp;
    std::vector<float> cost; // bits per stream byte at its final coding
    double t_pack = 0, t_depack = 0;
};

Coded model_search(const Streams& s, const Options& o)
{
    Coded c;
    c.tbits = pk::choose_tbits((uint32_t)s.stream.size());
    c.parts = search_parts(s.stream, s.part_lens, c.tbits, o.search, o.verbose);
    c.comp = pk::encode(s.stream.data(), c.parts, c.tbits, &c.cost);
    return c;
}

// Decode everything with the decoder (same source as the stub) and undo the
// x86 filter: any difference is an internal error, never a bad exe.
void verify(Coded& c, const Streams& s)
{
    double t1 = now_s();
    Bytes back = pk::decode(c.comp.data(), c.comp.size(), c.parts, c.tbits);
    c.t_depack = now_s() - t1;
    if (back != s.stream) throw std::runtime_error("internal error: decoded stream differs");
    uint32_t p = (uint32_t)s.table.size();
    for (auto& seg : s.segs) {
        Bytes b(back.begin() + p, back.begin() + p + seg.len);
        if (seg.code) pk_x86(b.data(), seg.len, seg.rva, (uint32_t)s.img.size(), 1);
        if (memcmp(b.data(), &s.img[seg.rva], seg.len))
            throw std::runtime_error("internal error: x86 filter mismatch");
        p += seg.len;
    }
}

// ------------------------------------------------------------------ layout

struct Layout {
    uint32_t first_rva = 0; // of the original image
    uint32_t shift = 0;     // D: the original sections move up by this, ImageBase down
    uint32_t base = 0;      // the packed exe's ImageBase
    Bytes hdr;              // the 512 bytes of headers (and what lives in their slack)
    uint32_t hdr_size = 0;
    Bytes pack;                                     // .pack raw data, padded to the file alignment
    uint32_t pack_used = 0;                         // ... of which used
    uint32_t imp_off = 0, iat_off = 0, imp_end = 0; // kernel32 import table outside the headers
    uint32_t exp_off = 0, exp_size = 0;             // export directory in .pack (or none)
    uint32_t exp_values = 0;                        // ... and the values in front of it
    Bytes s2;                                       // stage 2 + metadata, raw
    Bytes s2c;                                      // ... compressed with the stage-1 model
    size_t meta_size = 0;
    uint32_t mem_rva = 0, mem_size = 0, size_image = 0;
    uint32_t model_bytes = 0; // what stage 2 allocates for the model
};

uint32_t pack_rva(uint32_t off) { return 0x1000 + off; }

// The input's DWORD exports (pe.exports, sorted by name) as an export directory in .pack,
// with copies of their values in front of it. Uncompressed on purpose: the values are right
// in the file and in the mapped image from the first instruction on, whenever a driver or a
// tool reads them (issue 15 item 6; README, "Exports"). The values lie outside the range the
// data directory gives: an export whose RVA falls inside it is a forwarder to the loaders.
//   values[n] | directory (40) | functions[n] | names[n] | ordinals[n] (u16) | names, module
void append_exports(Layout& l, const PeImage& pe)
{
    if (pe.exports.empty()) return;
    Bytes& pack = l.pack;
    while (pack.size() % 4) pack.push_back(0);
    uint32_t n = (uint32_t)pe.exports.size();
    uint32_t values = (uint32_t)pack.size();
    uint32_t e = values + 4 * n;
    uint32_t funcs = e + 40, names = funcs + 4 * n, ords = names + 4 * n;
    pack.resize(ords + 2 * n, 0);
    auto add_string = [&](const std::string& t) {
        uint32_t at = (uint32_t)pack.size();
        pack.insert(pack.end(), t.begin(), t.end());
        pack.push_back(0);
        return at;
    };
    std::string module = pe.export_name.empty() ? "intro.exe" : pe.export_name;
    wr32(pack, e + 12, pack_rva(add_string(module)));
    wr32(pack, e + 16, 1); // ordinal base
    wr32(pack, e + 20, n);
    wr32(pack, e + 24, n);
    wr32(pack, e + 28, pack_rva(funcs));
    wr32(pack, e + 32, pack_rva(names));
    wr32(pack, e + 36, pack_rva(ords));
    for (uint32_t i = 0; i < n; i++) {
        wr32(pack, values + 4 * i, pe.exports[i].value);
        wr32(pack, funcs + 4 * i, pack_rva(values + 4 * i));
        wr16(pack, ords + 2 * i, i);
        wr32(pack, names + 4 * i, pack_rva(add_string(pe.exports[i].name)));
    }
    l.exp_off = e;
    l.exp_size = (uint32_t)pack.size() - e;
    l.exp_values = values;
}

// Stage 2 + metadata coded with the stage-1 model (pk_s1_*); verified with
// the same decoder stage 1 runs.
Bytes compress_stage2(const Bytes& s2)
{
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
    return buf;
}

void verify_stage2(const Bytes& s2c, const Bytes& s2)
{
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

// The stage-2 metadata (stage2.asm reads it at p_meta): oep, base, size,
// tbits, origbase, N, nparts, nseg, nprot, clen, then { len, cfg } per part.
Bytes stage2_metadata(const PeImage& pe, const Streams& s, const Coded& c, uint32_t first_rva)
{
    Bytes meta;
    put32(meta, pe.base + pe.entry);
    put32(meta, pe.base + first_rva);
    put32(meta, pe.size_image - first_rva);
    put32(meta, c.tbits);
    put32(meta, pe.base);
    put32(meta, pe.size_image);
    put32(meta, (uint32_t)c.parts.size());
    put32(meta, (uint32_t)s.segs.size());
    put32(meta, (uint32_t)pe.secs.size());
    put32(meta, (uint32_t)c.comp.size());
    for (auto& p : c.parts) {
        put32(meta, p.len);
        Bytes b = pk::cfg_bytes(p.cfg);
        meta.insert(meta.end(), b.begin(), b.end());
    }
    return meta;
}

// .pack raw: stage 1 | import table | stage 2 + metadata (compressed) | stream
// .bss: stage 2's state | stage 2 (runs there) | stage-1 counters
// The shift D is the smallest 64 KB multiple (at least min_shift) that leaves room below
// the original first section for .pack.
Layout build_layout(const PeImage& pe, const Streams& s, const Coded& c, const Stubs& stubs,
                    uint32_t min_shift, bool unaligned)
{
    Layout l;
    const Stub& stage1 = stubs.stage1;
    const Stub& stage2 = stubs.stage2;
    l.first_rva = pe.secs[0].rva;
    l.hdr_size = HDR_SIZE;
    l.hdr.assign(HDR_SIZE, 0);
    Bytes& hdr = l.hdr;
    // the kernel32 imports, in the headers (see HDR_*): IAT, descriptor, the DLL name in
    // stage 1's parameter block
    const char *fn1 = "GetModuleHandleA", *fn2 = "GetProcAddress";
    memcpy(&hdr[HDR_HINT1 + 2], fn1, strlen(fn1));
    memcpy(&hdr[HDR_HINT2 + 2], fn2, strlen(fn2));
    memcpy(&hdr[HDR_STRINGS], "kernel32.dll\0VirtualProtect\0", 28);
    wr32(hdr, HDR_IAT, HDR_HINT1);
    wr32(hdr, HDR_IAT + 4, HDR_HINT2);
    wr32(hdr, HDR_IMPORT + 12, HDR_STRINGS);
    wr32(hdr, HDR_IMPORT + 16, HDR_IAT);
    l.imp_off = l.imp_end = 0; // nothing of the import table is outside the headers
    l.iat_off = HDR_IAT;

    Bytes& pack = l.pack;
    pack = stage1.flat;
    while (pack.size() % 4) pack.push_back(0);
    append_exports(l, pe);

    Bytes meta = stage2_metadata(pe, s, c, l.first_rva);
    l.meta_size = meta.size();
    Bytes& s2 = l.s2;
    s2 = stage2.flat;
    s2.insert(s2.end(), meta.begin(), meta.end());
    uint32_t s2_off = (uint32_t)pack.size();
    // D must be known before stage 2 is relocated and compressed: budget its raw size
    uint32_t s2_max = (uint32_t)s2.size() + (uint32_t)s2.size() / 8 + 64;
    uint32_t pack_raw_est = s2_off + s2_max + (uint32_t)c.comp.size() + 64 * 16 + 256;
    uint32_t pack_end = 0x1000 + align_up(pack_raw_est, SECTION_ALIGN);
    l.shift =
        std::max<uint32_t>(std::max<uint32_t>(0x10000, min_shift),
                           align_up(pack_end > l.first_rva ? pack_end - l.first_rva : 0, 0x10000));
    if (pe.base < l.shift + 0x10000)
        refuse("relocations needed: ImageBase 0x%x is too low to place the %u KB stub area below "
               "it",
               pe.base, l.shift >> 10);
    l.base = pe.base - l.shift;
    uint32_t total = (uint32_t)s.stream.size();
    l.mem_rva = l.shift + align_up(pe.size_image, SECTION_ALIGN);
    // .bss: stage 2's state block (PK_MODEL_RESERVE zeroed bytes) | stage 2 | stage 1's
    // counters. The model memory is not in the image: stage 2 allocates it and frees it
    // before the intro starts.
    uint32_t s2_va = l.base + l.mem_rva + PK_MODEL_RESERVE;
    uint32_t tab_va =
        l.base + l.mem_rva + align_up(PK_MODEL_RESERVE + (uint32_t)s2.size(), SECTION_ALIGN);
    l.model_bytes = pk::mem_size(c.tbits, total) - PK_MODEL_RESERVE;
    l.mem_size = align_up((tab_va - l.base - l.mem_rva) + PK_S1_ENTRIES * 2, SECTION_ALIGN);
    l.size_image = l.mem_rva + l.mem_size;
    if ((uint64_t)l.base + l.size_image > 0x7FFF0000ull)
        refuse("image too large: packed image would exceed 2 GB");

    // stage 2: fill its parameters (position-independent: no fixups), compress
    uint32_t p2 = stage2.params;
    memcpy(&s2[p2 + 16], PK_OP1, sizeof PK_OP1);
    memcpy(&s2[p2 + 16 + 128], PK_OP2, sizeof PK_OP2);
    for (int k = 0; k <= 32; k++)
        wr16(s2, p2 + 16 + 128 + 64 + 2 * k, (uint16_t)pk_squash((k - 16) * 128));
    wr32(s2, p2 + 8, l.model_bytes);
    // stage 1's parameter block (stage 2 reads the IAT pointer at +20 and the two
    // strings at +28 there)
    wr32(s2, p2 + 12, l.base + HDR_PARAMS);
    // the blob (the compressed stream) follows stage 2; its address depends on
    // the compressed size of stage 2, which depends on that address: iterate
    // until it is stable
    uint32_t blob_off = s2_off;
    for (int it = 0; it < 8; it++) {
        wr32(s2, p2 + 4, l.base + 0x1000 + blob_off);
        l.s2c = compress_stage2(s2);
        uint32_t nb_off = s2_off + (uint32_t)l.s2c.size(); // the stream is read bytewise
        if (nb_off <= blob_off) break;                     // fits: pad up to blob_off
        blob_off = nb_off;
        if (it == 7) throw std::runtime_error("internal error: stage 2 layout does not settle");
    }
    verify_stage2(l.s2c, s2);
    if (l.s2c.size() > s2_max) throw std::runtime_error("internal error: stage 2 estimate");
    pack.insert(pack.end(), l.s2c.begin(), l.s2c.end());
    if (pack.size() > blob_off) throw std::runtime_error("internal error: blob offset");
    pack.resize(blob_off, 0);

    pack.insert(pack.end(), c.comp.begin(), c.comp.end());
    if (pack.size() > pack_raw_est) throw std::runtime_error("internal error: layout estimate");
    l.pack_used = (uint32_t)pack.size();
    if (!unaligned) pack.resize(align_up((uint32_t)pack.size(), FILE_ALIGN), 0);

    // stage 1 runs at base + 0x1000 (position-independent: no fixups); its parameters
    wr32(hdr, HDR_PARAMS + 0, l.base + 0x1000 + s2_off);
    wr32(hdr, HDR_PARAMS + 4, (uint32_t)l.s2c.size());
    wr32(hdr, HDR_PARAMS + 8, s2_va);
    wr32(hdr, HDR_PARAMS + 12, (uint32_t)s2.size());
    wr32(hdr, HDR_PARAMS + 16, tab_va);
    wr32(hdr, HDR_PARAMS + 20, l.base + HDR_IAT);
    wr32(hdr, HDR_PARAMS + 24, s2_va + stage2.entry);
    return l;
}

// ------------------------------------------------------------------ headers

Bytes write_headers(const PeImage& pe, const Layout& l, const Stubs& stubs)
{
    uint32_t pack_raw = (uint32_t)l.pack.size();
    Bytes out = l.hdr;
    out[0] = 'M';
    out[1] = 'Z';
    wr32(out, 0x3C, HDR_PE);
    wr32(out, HDR_PE, 0x00004550);
    uint32_t fh = HDR_PE + 4, oh = fh + 20;
    wr16(out, fh, 0x14C);
    wr16(out, fh + 2, HDR_NSEC);
    wr16(out, fh + 16, 224);
    // RELOCS_STRIPPED | EXECUTABLE_IMAGE | 32BIT_MACHINE (+ LARGE_ADDRESS_AWARE if the input had it)
    wr16(out, fh + 18, 0x0103 | (pe.file_ch & 0x0020));
    wr16(out, oh, 0x10B);
    wr16(out, oh + 2, pe.linker_ver);
    wr32(out, oh + 4, pack_raw);                          // SizeOfCode
    wr32(out, oh + 8, 0);                                 // SizeOfInitializedData
    wr32(out, oh + 12, l.size_image - 0x1000 - pack_raw); // SizeOfUninitializedData (approx)
    wr32(out, oh + 16, 0x1000 + stubs.stage1.entry);
    wr32(out, oh + 20, 0x1000);                // BaseOfCode
    wr32(out, oh + 24, l.shift + l.first_rva); // BaseOfData
    wr32(out, oh + 28, l.base);
    wr32(out, oh + 32, SECTION_ALIGN);
    wr32(out, oh + 36, FILE_ALIGN);
    wr32(out, oh + 40, pe.os_ver);
    wr32(out, oh + 44, pe.img_ver);
    wr32(out, oh + 48, pe.sub_ver);
    wr32(out, oh + 56, l.size_image);
    wr32(out, oh + 60, l.hdr_size);
    wr16(out, oh + 68, pe.subsystem);
    // no ASLR (fixed base), no forced integrity; NX_COMPAT and the rest are kept
    wr16(out, oh + 70, pe.dll_ch & ~0x00E0u);
    wr32(out, oh + 72, pe.stack_res);
    wr32(out, oh + 76, pe.stack_com);
    wr32(out, oh + 80, pe.heap_res);
    wr32(out, oh + 84, pe.heap_com);
    wr32(out, oh + 92, 16);
    uint32_t dd = oh + 96;
    if (l.exp_size) {
        wr32(out, dd, pack_rva(l.exp_off));
        wr32(out, dd + 4, l.exp_size);
    }
    wr32(out, dd + 8 * 1, HDR_IMPORT);
    wr32(out, dd + 8 * 1 + 4, 40);
    if (pe.dir_rva[2]) {
        wr32(out, dd + 8 * 2, l.shift + pe.dir_rva[2]);
        wr32(out, dd + 8 * 2 + 4, pe.dir_size[2]);
    }
    wr32(out, dd + 8 * 12, HDR_IAT);
    wr32(out, dd + 8 * 12 + 4, 12);
    auto sect = [&](uint32_t index, const char* name, uint32_t rva, uint32_t vs, uint32_t raw,
                    uint32_t ptr, uint32_t ch) {
        uint32_t o = HDR_SECTIONS + 40 * index;
        memcpy(&out[o], name, std::min<size_t>(8, strlen(name)));
        wr32(out, o + 8, vs);
        wr32(out, o + 12, rva);
        wr32(out, o + 16, raw);
        wr32(out, o + 20, ptr);
        wr32(out, o + 36, ch);
    };
    // .pack: code, read, execute; .data: uninitialized data, read, write
    uint32_t image_rva = l.shift + l.first_rva;
    sect(0, ".pack", 0x1000, image_rva - 0x1000, pack_raw, l.hdr_size, 0x60000060);
    sect(1, ".data", image_rva, l.size_image - image_rva, 0, 0, 0xC0000080);
    out.insert(out.end(), l.pack.begin(), l.pack.end());
    return out;
}

// ------------------------------------------------------------------ report

std::string json_string(const std::string& s)
{
    std::string r = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            r += '\\';
            r += (char)c;
        } else if (c < 0x20 || c >= 0x7F) {
            // bytes outside printable ASCII as \u00XX: always valid JSON (Latin-1 reading)
            char b[8];
            snprintf(b, sizeof b, "\\u%04x", c);
            r += b;
        } else
            r += (char)c;
    }
    return r + "\"";
}

struct PartFigures {
    double table = 0, code = 0, data = 0, names = 0; // compressed bytes
};

PartFigures part_figures(const Streams& s, const Coded& c)
{
    double bits[4] = {};
    uint32_t t = (uint32_t)s.table.size(), code_end = t + (uint32_t)s.code.size(),
             data_end = code_end + (uint32_t)s.data.size();
    for (uint32_t i = 0; i < (uint32_t)c.cost.size(); i++)
        bits[i < t ? 0 : i < code_end ? 1 : i < data_end ? 2 : 3] += c.cost[i];
    return {bits[0] / 8, bits[1] / 8, bits[2] / 8, bits[3] / 8};
}

struct SymbolCost {
    double packed;
    Symbol sym;
};

std::vector<SymbolCost> symbol_costs(const std::vector<Symbol>& syms, const PeImage& pe,
                                     const Streams& s, const Coded& c)
{
    // cost per VA: rva -> (len, stream pos)
    std::map<uint32_t, std::pair<uint32_t, uint32_t>> segmap;
    uint32_t p = (uint32_t)s.table.size();
    for (auto& seg : s.segs) {
        segmap[seg.rva] = {seg.len, p};
        p += seg.len;
    }
    auto cost_at = [&](uint32_t va) -> double {
        if (va < pe.base) return 0;
        uint32_t rva = va - pe.base;
        auto it = segmap.upper_bound(rva);
        if (it == segmap.begin()) return 0;
        --it;
        if (rva >= it->first + it->second.first) return 0;
        return c.cost[it->second.second + rva - it->first];
    };
    std::vector<SymbolCost> v;
    for (auto& sym : syms) {
        double b = 0;
        for (uint32_t i = 0; i < sym.size; i++) b += cost_at(sym.addr + i);
        v.push_back({b / 8, sym});
    }
    std::stable_sort(v.begin(), v.end(),
                     [](const SymbolCost& a, const SymbolCost& b) { return a.packed > b.packed; });
    return v;
}

struct Report {
    std::string head, text, json;
};

Report make_report(const Options& o, const PeImage& pe, const Bytes& file, const Bytes& out,
                   const Streams& s, const Coded& c, const Layout& l, const Stubs& stubs,
                   const std::vector<Symbol>& map_symbols, const LzmaFigures& lz)
{
    PartFigures f = part_figures(s, c);
    long xz = lz.preset;
    uint32_t pad = (uint32_t)l.pack.size() - l.pack_used;
    std::ostringstream rep;
    char line[512];
    auto put = [&](const char* fmt, ...) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(line, sizeof line, fmt, ap);
        va_end(ap);
        rep << line;
    };
    put("pack report for %s -> %s\n\n", o.in.c_str(), o.out.c_str());
    put("%-34s %10s\n", "part", "bytes");
    put("%-34s %10u\n", "headers (file)", l.hdr_size);
    put("%-34s %10zu\n", "stub stage 1 (raw)", stubs.stage1.flat.size());
    put("%-34s %10zu   (%zu bytes unpacked: %zu code + tables, %zu metadata)\n",
        "stub stage 2 (order-0/1 compressed)", l.s2c.size(), l.s2.size(), stubs.stage2.flat.size(),
        l.meta_size);
    put("%-34s %10u   (IAT, descriptor, names and stage 1's parameters: in the headers)\n",
        "kernel32 import table (raw)", l.imp_end - l.imp_off);
    if (l.exp_size)
        put("%-34s %10u   (%zu DWORD exports)\n", "export directory (raw)",
            l.exp_size + l.exp_off - l.exp_values, pe.exports.size());
    put("%-34s %10.1f   (%zu bytes unpacked)\n", "segment/protection table (compr.)", f.table,
        s.table.size());
    put("%-34s %10.1f   (%zu bytes unpacked)\n", "code (compressed)", f.code, s.code.size());
    put("%-34s %10.1f   (%zu bytes unpacked)\n", "data (compressed)", f.data, s.data.size());
    put("%-34s %10.1f   (%zu bytes unpacked, %zu DLLs)\n", "import names (compressed)", f.names,
        s.names.size(), pe.imports.size());
    put("%-34s %10zu\n", "compressed stream total", c.comp.size());
    put("%-34s %10u\n", "file alignment padding", pad);
    put("%-34s %10zu\n\n", "packed file", out.size());
    put("model: %u table bits, %zu parts\n", c.tbits, c.parts.size());
    for (size_t k = 0; k < c.parts.size(); k++) {
        const PkCfg& cf = c.parts[k].cfg;
        put("  part %zu (%s, %u bytes): mask/structure", k,
            (k == 0 && !s.code.empty()) ? "code" : "data", c.parts[k].len);
        for (int i = 0; i < cf.n; i++) put(" %02X/%02X", cf.mask[i], cf.sel[i]);
        put("; limit %u lr %u mix %u/%u match %u\n", cf.limit, cf.lr, cf.mix[0],
            cf.mix[1] == 0xFF ? 255 : cf.mix[1], cf.mml);
    }
    for (auto& n : pe.notes) put("note: %s\n", n.c_str());
    std::vector<SymbolCost> syms;
    if (!o.map.empty()) {
        syms = symbol_costs(map_symbols, pe, s, c);
        put("\nper symbol (from %s), compressed bytes = sum of -log2 p of its bits / 8:\n",
            o.map.c_str());
        put("%10s %8s %6s  %-10s %s\n", "packed", "size", "bpb", "address", "symbol");
        for (auto& e : syms)
            put("%10.1f %8u %6.2f  0x%08x %s\n", e.packed, e.sym.size,
                e.sym.size ? e.packed * 8 / e.sym.size : 0.0, e.sym.addr,
                pretty_label(e.sym.name).c_str());
    }
    // the headline: what the model achieves (the stream against the best raw LZMA of the
    // same input) and what the exe pays on top of it (everything but the stream and the
    // file alignment padding), on one line every build
    uint32_t fixed = (uint32_t)out.size() - (uint32_t)c.comp.size() - pad;
    char lzma_text[96];
    if (lz.best > 0)
        snprintf(lzma_text, sizeof lzma_text, "%.3f x best raw LZMA %ld (x86, lc%d lp%d pb%d)",
                 (double)c.comp.size() / (double)lz.best, lz.best, lz.lc, lz.lp, lz.pb);
    else
        snprintf(lzma_text, sizeof lzma_text, "no LZMA figure (liblzma failed)");
    char exports_text[32] = "";
    if (l.exp_size)
        snprintf(exports_text, sizeof exports_text, ", exports %u",
                 l.exp_size + l.exp_off - l.exp_values);
    char head[640];
    snprintf(head, sizeof head,
             "pack: %s: packed %zu bytes, unpacked %zu bytes; stream %zu bytes = %s; fixed cost %u "
             "bytes (headers %u with the imports, stage 1 %zu, stage 2 %zu%s) + padding %u; pack "
             "%.2fs, depack %.2fs\n",
             o.out.c_str(), out.size(), file.size(), c.comp.size(), lzma_text, fixed, l.hdr_size,
             stubs.stage1.flat.size(), l.s2c.size(), exports_text, pad, c.t_pack, c.t_depack);

    // the same figures as data, for the size ledger and other tools
    std::ostringstream js;
    char num[64];
    auto fixed1 = [&](double v) {
        snprintf(num, sizeof num, "%.1f", v);
        return std::string(num);
    };
    js << "{\n  \"input\": " << json_string(o.in) << ",\n  \"output\": " << json_string(o.out)
       << ",\n  \"packed_bytes\": " << out.size() << ",\n  \"unpacked_bytes\": " << file.size()
       << ",\n  \"xz_raw_bytes\": " << xz << ",\n  \"best_raw_lzma_bytes\": " << lz.best
       << ",\n  \"stream_bytes\": " << c.comp.size() << ",\n  \"fixed_bytes\": " << fixed
       << ",\n  \"pack_seconds\": " << fixed1(c.t_pack)
       << ",\n  \"parts\": {\n    \"headers\": " << l.hdr_size
       << ",\n    \"stub_stage1\": " << stubs.stage1.flat.size()
       << ",\n    \"stub_stage2\": " << l.s2c.size()
       << ",\n    \"import_table\": " << (l.imp_end - l.imp_off)
       << ",\n    \"exports\": " << (l.exp_size ? l.exp_size + l.exp_off - l.exp_values : 0)
       << ",\n    \"segment_table\": " << fixed1(f.table) << ",\n    \"code\": " << fixed1(f.code)
       << ",\n    \"data\": " << fixed1(f.data) << ",\n    \"import_names\": " << fixed1(f.names)
       << ",\n    \"padding\": " << pad
       << "\n  },\n  \"unpacked\": {\n    \"stub_stage2\": " << l.s2.size()
       << ",\n    \"segment_table\": " << s.table.size() << ",\n    \"code\": " << s.code.size()
       << ",\n    \"data\": " << s.data.size() << ",\n    \"import_names\": " << s.names.size()
       << "\n  },\n  \"notes\": [";
    for (size_t i = 0; i < pe.notes.size(); i++) js << (i ? ", " : "") << json_string(pe.notes[i]);
    js << "],\n  \"symbols\": [";
    for (size_t i = 0; i < syms.size(); i++) {
        snprintf(num, sizeof num, "0x%08x", syms[i].sym.addr);
        js << (i ? ",\n    " : "\n    ")
           << "{\"name\": " << json_string(pretty_label(syms[i].sym.name)) << ", \"address\": \""
           << num << "\", \"size\": " << syms[i].sym.size
           << ", \"packed\": " << fixed1(syms[i].packed) << "}";
    }
    js << (syms.empty() ? "]" : "\n  ]") << "\n}\n";
    return {head, rep.str(), js.str()};
}

// ------------------------------------------------------------------ driver

int pack_exe(const Options& o)
{
    double t0 = now_s();
    Bytes file = read_input(o.in);
    PeImage pe = parse_pe(file);
    // everything that can fail on the command line's files fails before any output is written
    std::vector<Symbol> map_symbols;
    if (!o.map.empty()) map_symbols = parse_map(o.map);
    // the yardstick, computed from the input in memory (the output may replace the input file)
    auto lzma = std::async(std::launch::async, raw_lzma, std::cref(file));
    Stubs stubs = load_stubs();
    // The stream holds resource RVAs, which depend on the layout's shift, which depends on
    // the compressed size: with resources, code again until the shift holds (it only grows,
    // in 64 KB steps).
    uint32_t shift = 0;
    Streams streams;
    Coded coded;
    Layout layout;
    for (int round = 0;; round++) {
        streams = build_streams(pe, shift);
        coded = model_search(streams, o);
        coded.t_pack = now_s() - t0;
        verify(coded, streams);
        layout = build_layout(pe, streams, coded, stubs, shift, o.unaligned);
        if (!pe.dir_rva[2] || layout.shift == shift) break;
        if (round == 4) throw std::runtime_error("internal error: resource layout does not settle");
        shift = layout.shift;
    }
    Bytes out = write_headers(pe, layout, stubs);
    Report r =
        make_report(o, pe, file, out, streams, coded, layout, stubs, map_symbols, lzma.get());
    std::vector<Output> outputs{{o.out, out}};
    if (!o.report.empty()) outputs.push_back({o.report, to_bytes(r.head + "\n" + r.text)});
    if (!o.json.empty()) outputs.push_back({o.json, to_bytes(r.json)});
    write_outputs(outputs);
    fputs(r.head.c_str(), stdout);
    if (o.verbose) fputs(r.text.c_str(), stderr);
    return 0;
}

} // namespace
} // namespace pack

int main(int argc, char** argv)
{
    pack::Options o;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) pack::usage();
            return argv[++i];
        };
        if (a == "-o")
            o.out = next();
        else if (a == "--map")
            o.map = next();
        else if (a == "--report")
            o.report = next();
        else if (a == "--unaligned")
            o.unaligned = true;
        else if (a == "--json")
            o.json = next();
        else if (a == "--model-only") {
            o.model_only = true;
            o.in = next();
        } else if (a == "--x86")
            o.x86 = true;
        else if (a == "--fast")
            o.search = 0; // the default since the search became optional; kept for scripts
        else if (a == "-v" || a == "--verbose")
            o.verbose = true;
        else if (a == "--search")
            o.search = pack::parse_count("--search", next());
        else if (!a.empty() && a[0] == '-')
            pack::usage();
        else if (o.in.empty())
            o.in = a;
        else
            pack::usage();
    }
    if (o.in.empty() || (!o.model_only && o.out.empty())) pack::usage();
    try {
        return o.model_only ? pack::model_only(o) : pack::pack_exe(o);
    } catch (const pack::Refuse& e) {
        fprintf(stderr, "pack: %s: %s\n", o.in.c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        fprintf(stderr, "pack: %s: %s\n", o.in.c_str(), e.what());
        return 2;
    }
}
