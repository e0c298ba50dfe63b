// pe.h - reading the input PE: the byte helpers, the refusal exception and the
// parsed image (headers, sections, imports) with every check that decides
// whether the packer can pack it correctly.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pack {

using Bytes = std::vector<uint8_t>;

// An input the packer refuses: exit code 1 with "pack: FILE: reason".
struct Refuse : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void refuse(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

uint32_t rd16(const Bytes& b, size_t o);
uint32_t rd32(const Bytes& b, size_t o);
void wr16(Bytes& b, size_t o, uint32_t v);
void wr32(Bytes& b, size_t o, uint32_t v);
void put32(Bytes& b, uint32_t v);
uint32_t align_up(uint32_t v, uint32_t a);

// A section name as it may be printed: printable ASCII kept, other bytes as \xNN, an
// empty name as "#N" (its 1-based index).
std::string printable_name(const uint8_t* raw, size_t n, uint32_t index);

struct Section {
    std::string name;
    uint32_t vsize, rva, rawsize, rawptr, ch;
};

struct Import {
    std::string dll;
    uint32_t iat_rva;
    std::vector<std::string> names; // "\x01" + lo + hi for ordinals
};

// A DWORD the input exports by name (NvOptimusEnablement and the like, issue 15 item 6):
// the packed exe exports a copy of its value from uncompressed .pack data.
struct Export {
    std::string name;
    uint32_t rva;
    uint32_t value;
};

struct PeImage {
    uint32_t base = 0, entry = 0, size_image = 0, sec_align = 0, file_align = 0, size_headers = 0;
    uint32_t file_ch = 0, subsystem = 0, dll_ch = 0;
    uint32_t stack_res = 0, stack_com = 0, heap_res = 0, heap_com = 0;
    uint32_t os_ver = 0, img_ver = 0, sub_ver = 0, linker_ver = 0;
    uint32_t dir_rva[16] = {}, dir_size[16] = {};
    std::vector<Section> secs;
    Bytes img; // the mapped image (import structures zeroed)
    std::vector<Import> imports;
    std::vector<Export> exports; // sorted by name (the loader's binary search needs it)
    std::string export_name;     // the export directory's own name for the module
    std::vector<std::string> notes;
};

// Parse and check everything; refuse what cannot be packed correctly.
PeImage parse_pe(const Bytes& f);

// Add delta to the RVA of every resource data entry of the directory at dir_rva in img
// (the packed exe's image base is lower than the input's by delta). Refuses a malformed tree.
void shift_resources(Bytes& img, uint32_t dir_rva, uint32_t delta);

bool is_code_section(uint32_t characteristics);

} // namespace pack
