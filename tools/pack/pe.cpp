// pe.cpp - reading and checking the input PE (pe.h).
#include "pe.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <utility>

namespace pack {

void refuse(const char* fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    throw Refuse(buf);
}

uint32_t rd16(const Bytes& b, size_t o)
{
    if (o + 2 > b.size() || o + 2 < o)
        refuse("truncated or malformed PE (read at 0x%zx past the end)", o);
    return b[o] | b[o + 1] << 8;
}

uint32_t rd32(const Bytes& b, size_t o)
{
    if (o + 4 > b.size() || o + 4 < o)
        refuse("truncated or malformed PE (read at 0x%zx past the end)", o);
    return b[o] | b[o + 1] << 8 | b[o + 2] << 16 | (uint32_t)b[o + 3] << 24;
}

void wr16(Bytes& b, size_t o, uint32_t v)
{
    b[o] = (uint8_t)v;
    b[o + 1] = (uint8_t)(v >> 8);
}

void wr32(Bytes& b, size_t o, uint32_t v)
{
    for (int i = 0; i < 4; i++) b[o + i] = (uint8_t)(v >> (8 * i));
}

void put32(Bytes& b, uint32_t v)
{
    for (int i = 0; i < 4; i++) b.push_back((uint8_t)(v >> (8 * i)));
}

uint32_t align_up(uint32_t v, uint32_t a)
{
    // callers pass checked alignments; 64-bit so that no value wraps round to 0
    uint64_t r = ((uint64_t)v + a - 1) / a * a;
    if (r > 0xFFFFFFFFu) refuse("malformed PE: size 0x%x does not align to 0x%x", v, a);
    return (uint32_t)r;
}

std::string printable_name(const uint8_t* raw, size_t n, uint32_t index)
{
    std::string r;
    for (size_t i = 0; i < n && raw[i]; i++) {
        if (raw[i] >= 0x20 && raw[i] < 0x7F && raw[i] != '\\')
            r += (char)raw[i];
        else {
            char b[8];
            snprintf(b, sizeof b, "\\x%02x", raw[i]);
            r += b;
        }
    }
    if (r.empty()) r = "#" + std::to_string(index + 1);
    return r;
}

bool is_code_section(uint32_t characteristics) { return (characteristics & 0x20000020) != 0; }

namespace {

void read_headers(const Bytes& f, PeImage& pe, uint32_t& nsec, uint32_t& section_table)
{
    if (f.size() < 64) refuse("truncated file (%zu bytes): not a PE executable", f.size());
    if (f[0] != 'M' || f[1] != 'Z') refuse("not a PE executable (no MZ signature)");
    uint32_t lfa = rd32(f, 0x3C);
    if (lfa > f.size() || rd32(f, lfa) != 0x00004550)
        refuse("not a PE executable (no PE signature)");
    uint32_t fh = lfa + 4;
    uint32_t machine = rd16(f, fh);
    nsec = rd16(f, fh + 2);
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
    section_table = oh + opt_size;
}

void check_directories(PeImage& pe)
{
    if (pe.sec_align != 0x1000)
        refuse("unsupported SectionAlignment 0x%x (need 0x1000)", pe.sec_align);
    // PE format: a power of two from 512 up to SectionAlignment (a larger or odd value also
    // made the raw-size arithmetic wrap)
    if (pe.file_align < 0x200 || pe.file_align > pe.sec_align ||
        (pe.file_align & (pe.file_align - 1)))
        refuse("unsupported FileAlignment 0x%x (need a power of two from 0x200 to 0x%x)",
               pe.file_align, pe.sec_align);
    // (pefile flags sections over 256 MB; the model memory comes on top)
    if (pe.size_image == 0 || pe.size_image > (192u << 20))
        refuse("image too large: SizeOfImage 0x%x (at most 192 MB)", pe.size_image);
    if (pe.base % 0x10000) refuse("ImageBase 0x%x is not a multiple of 64 KB", pe.base);
    // the loaders find these by their RVA alone (a Size of 0 does not switch them off)
    if (pe.dir_rva[9]) refuse("input has a TLS directory (TLS callbacks are not supported)");
    if (pe.dir_rva[14]) refuse("input is a .NET (CLR) image");
    if (pe.dir_rva[13]) refuse("input has delay-load imports (not supported)");
    if (pe.dir_rva[5] && pe.dir_size[5]) {
        if (pe.dll_ch & 0x0040)
            refuse("relocations needed: image is DYNAMIC_BASE with a relocation table; "
                   "link with -Wl,--disable-dynamicbase");
        pe.notes.push_back("relocation table dropped (the image keeps its preferred base)");
    }
    if (pe.dir_rva[2])
        pe.notes.push_back("resources are compressed: FindResource, LoadResource and LoadString "
                           "work once the exe runs; icon, manifest and version info are lost");
    if (pe.dir_rva[10] && pe.dir_size[10]) pe.notes.push_back("load config directory dropped");
}

void read_sections(const Bytes& f, PeImage& pe, uint32_t nsec, uint32_t st)
{
    if (nsec == 0 || nsec > 96) refuse("malformed PE: %u sections", nsec);
    uint32_t expect = 0;
    for (uint32_t i = 0; i < nsec; i++) {
        uint32_t o = st + 40 * i;
        Section s;
        if (o + 40 > f.size()) refuse("truncated or malformed PE (section table)");
        s.name = printable_name(&f[o], 8, i);
        const char* nm = s.name.c_str();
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
        // the loader maps the raw data up to the aligned virtual size; the packer copies
        // min(raw, virtual) bytes: both must lie in the file (64-bit sums: no wrap)
        uint64_t mapped = std::min<uint64_t>(s.rawsize, (uint64_t)align_up(s.vsize, pe.file_align));
        if (s.rawsize && (uint64_t)s.rawptr + mapped > f.size())
            refuse("truncated file: section %s data lies beyond the end of the file", nm);
        expect = s.rva + align_up(s.vsize, 0x1000);
        pe.secs.push_back(s);
    }
    if (pe.secs[0].rva < 0x1000) refuse("malformed PE: first section at RVA 0x%x", pe.secs[0].rva);
    if (pe.size_headers > pe.secs[0].rva || pe.size_headers > f.size())
        refuse("malformed PE: SizeOfHeaders 0x%x", pe.size_headers);
}

void map_image(const Bytes& f, PeImage& pe)
{
    pe.img.assign(pe.size_image, 0);
    memcpy(pe.img.data(), f.data(), pe.size_headers);
    for (auto& s : pe.secs) {
        uint32_t n = std::min(s.rawsize, s.vsize);
        if (n && (uint64_t)s.rawptr + n > f.size())
            refuse("truncated file: section %s data lies beyond the end of the file",
                   s.name.c_str());
        if (n) memcpy(&pe.img[s.rva], &f[s.rawptr], n);
    }
    bool ep_ok = false;
    for (auto& s : pe.secs)
        if (pe.entry >= s.rva && pe.entry < s.rva + s.vsize && is_code_section(s.ch)) ep_ok = true;
    if (!ep_ok) refuse("entry point 0x%x is not in a code section", pe.entry);
}

// Reads the import descriptors into pe.imports and returns the ranges of the
// import structures (descriptors, thunks, names) to zero in the image.
std::vector<std::pair<uint32_t, uint32_t>> read_imports(PeImage& pe)
{
    const Bytes& im = pe.img;
    auto istr = [&](uint32_t rva, const char* what) {
        std::string s;
        if (rva >= im.size()) refuse("malformed import table (%s name at RVA 0x%x)", what, rva);
        for (uint32_t i = rva; i < im.size() && im[i]; i++) {
            s += (char)im[i];
            if (s.size() > 512) refuse("malformed import table (%s name too long)", what);
        }
        return s;
    };
    std::vector<std::pair<uint32_t, uint32_t>> zero;
    // Windows and Wine walk the descriptors from the RVA whatever Size says, and stop at the
    // first one without a name or an IAT
    if (!pe.dir_rva[1]) return zero;
    uint32_t d = pe.dir_rva[1];
    for (;; d += 20) {
        if ((uint64_t)d + 20 > im.size()) refuse("malformed import table (descriptors)");
        uint32_t oft = rd32(im, d), name = rd32(im, d + 12), ft = rd32(im, d + 16);
        if (!name || !ft) break;
        if (pe.imports.size() >= 4096) refuse("malformed import table (descriptors)");
        Import imp;
        imp.dll = istr(name, "DLL");
        if (imp.dll.empty()) refuse("malformed import table (empty DLL name)");
        zero.push_back({name, (uint32_t)imp.dll.size() + 1});
        imp.iat_rva = ft;
        uint32_t th = oft ? oft : ft;
        uint32_t k = 0;
        for (;; k++) {
            uint32_t e = rd32(im, (size_t)th + 4 * (size_t)k);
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
    return zero;
}

const Section* section_at(const PeImage& pe, uint32_t rva)
{
    for (auto& s : pe.secs)
        if (rva >= s.rva && rva - s.rva < s.vsize) return &s;
    return nullptr;
}

// Exports are accepted when every one is a named DWORD in a data section: what hybrid-GPU
// drivers look for. Returns the ranges of the export structures to zero in the image (the
// packed exe carries its own export directory).
std::vector<std::pair<uint32_t, uint32_t>> read_exports(PeImage& pe)
{
    std::vector<std::pair<uint32_t, uint32_t>> zero;
    uint32_t d = pe.dir_rva[0];
    if (!d) return zero;
    const Bytes& im = pe.img;
    if ((uint64_t)d + 40 > im.size()) refuse("malformed export directory (RVA 0x%x)", d);
    uint32_t name = rd32(im, d + 12), nfunc = rd32(im, d + 20), nnames = rd32(im, d + 24);
    uint32_t funcs = rd32(im, d + 28), names = rd32(im, d + 32), ords = rd32(im, d + 36);
    if (nfunc > 256 || nnames > nfunc)
        refuse("malformed export directory (%u functions, %u names)", nfunc, nnames);
    if (nnames != nfunc)
        refuse("input exports by ordinal only (%u of %u exports have no name): only named "
               "DWORD exports can be packed",
               nfunc - nnames, nfunc);
    auto str = [&](uint32_t rva) {
        std::string r;
        for (uint64_t i = rva; i < im.size() && im[i]; i++) {
            if (r.size() >= 256 || im[i] < 0x20 || im[i] >= 0x7F)
                refuse("malformed export directory (a name at RVA 0x%x)", rva);
            r += (char)im[i];
        }
        if (r.empty()) refuse("malformed export directory (an empty name at RVA 0x%x)", rva);
        return r;
    };
    pe.export_name = name ? str(name) : "";
    zero.push_back({d, 40});
    if (name) zero.push_back({name, (uint32_t)pe.export_name.size() + 1});
    zero.push_back({funcs, 4 * nfunc});
    zero.push_back({names, 4 * nnames});
    zero.push_back({ords, 2 * nnames});
    for (uint32_t i = 0; i < nnames; i++) {
        uint32_t nrva = rd32(im, (uint64_t)names + 4 * (uint64_t)i);
        uint32_t ord = rd16(im, (uint64_t)ords + 2 * (uint64_t)i);
        if (ord >= nfunc) refuse("malformed export directory (ordinal index %u)", ord);
        uint32_t rva = rd32(im, (uint64_t)funcs + 4 * (uint64_t)ord);
        Export e{str(nrva), rva, 0};
        zero.push_back({nrva, (uint32_t)e.name.size() + 1});
        // a forwarder's RVA points into the export directory itself
        if (rva >= d && rva - d < pe.dir_size[0])
            refuse("input forwards export %s: only DWORD exports can be packed", e.name.c_str());
        const Section* sec = section_at(pe, rva);
        if (!sec || (uint64_t)rva + 4 > (uint64_t)sec->rva + sec->vsize)
            refuse("malformed export directory (%s at RVA 0x%x is outside the sections)",
                   e.name.c_str(), rva);
        if (is_code_section(sec->ch))
            refuse("input exports code (%s in section %s): only DWORD exports such as "
                   "NvOptimusEnablement can be packed",
                   e.name.c_str(), sec->name.c_str());
        e.value = rd32(im, rva);
        pe.exports.push_back(e);
    }
    std::sort(pe.exports.begin(), pe.exports.end(),
              [](const Export& a, const Export& b) { return a.name < b.name; });
    for (size_t i = 1; i < pe.exports.size(); i++)
        if (pe.exports[i].name == pe.exports[i - 1].name)
            refuse("malformed export directory (%s exported twice)", pe.exports[i].name.c_str());
    return zero;
}

} // namespace

void shift_resources(Bytes& img, uint32_t dir_rva, uint32_t delta)
{
    // IMAGE_RESOURCE_DIRECTORY: 16 bytes, then (named + id) entries of {name, offset}; an
    // offset with the top bit set is a subdirectory, else a data entry {RVA, size, codepage,
    // reserved}. Offsets are relative to the directory; only the data RVAs move.
    std::vector<uint32_t> todo{0};
    std::vector<bool> seen_dir, seen_data;
    auto mark = [&](std::vector<bool>& seen, uint32_t off) {
        if (seen.empty()) seen.assign(img.size() - dir_rva + 1, false);
        if (seen[off]) return false;
        seen[off] = true;
        return true;
    };
    if (dir_rva >= img.size()) refuse("malformed resource directory (RVA 0x%x)", dir_rva);
    size_t dirs = 0;
    while (!todo.empty()) {
        uint32_t off = todo.back();
        todo.pop_back();
        uint64_t at = (uint64_t)dir_rva + off;
        if (at + 16 > img.size()) refuse("malformed resource directory (at 0x%x)", off);
        if (!mark(seen_dir, off)) continue;
        if (++dirs > 65536) refuse("malformed resource directory (too many directories)");
        uint32_t n = rd16(img, at + 12) + rd16(img, at + 14);
        for (uint32_t i = 0; i < n; i++) {
            uint64_t e = at + 16 + 8 * (uint64_t)i;
            if (e + 8 > img.size()) refuse("malformed resource directory (entries at 0x%x)", off);
            uint32_t child = rd32(img, e + 4);
            if (child & 0x80000000u) {
                todo.push_back(child & 0x7FFFFFFFu);
                continue;
            }
            uint64_t data = (uint64_t)dir_rva + child;
            if (data + 16 > img.size()) refuse("malformed resource directory (data entry)");
            if (!mark(seen_data, child)) continue; // shared by two names: moved once
            uint32_t rva = rd32(img, data), size = rd32(img, data + 4);
            if ((uint64_t)rva + size > img.size())
                refuse("malformed resource directory (data at RVA 0x%x outside the image)", rva);
            wr32(img, data, rva + delta);
        }
    }
}

PeImage parse_pe(const Bytes& f)
{
    PeImage pe;
    uint32_t nsec = 0, section_table = 0;
    read_headers(f, pe, nsec, section_table);
    check_directories(pe);
    read_sections(f, pe, nsec, section_table);
    map_image(f, pe);
    auto zero = read_imports(pe);
    auto zero_exports = read_exports(pe);
    zero.insert(zero.end(), zero_exports.begin(), zero_exports.end());
    if (!pe.exports.empty())
        pe.notes.push_back(std::to_string(pe.exports.size()) +
                           " DWORD export(s): the packed exe exports copies of their values, "
                           "uncompressed in .pack");
    // the image is never relocated: its relocation table is dead weight too
    if (pe.dir_rva[5] && pe.dir_size[5]) zero.push_back({pe.dir_rva[5], pe.dir_size[5]});
    // The stub rebuilds every IAT from the name list: the original import
    // structures would be dead weight in the compressed image.
    for (auto& z : zero)
        for (uint64_t i = z.first; i < (uint64_t)z.first + z.second && i < pe.img.size(); i++)
            pe.img[i] = 0;
    return pe;
}

} // namespace pack
