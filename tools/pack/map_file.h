// map_file.h - the symbols of a GNU ld map file (-Wl,-Map), for the per-symbol
// part of the pack report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pack {

struct Symbol {
    uint32_t addr, size;
    std::string name;
};

// Input sections and the symbols inside them, as consecutive address ranges.
std::vector<Symbol> parse_map(const std::string& path);

// ".text$_Z3fooi /path/obj.o" -> ".text foo(int) (obj.o)"; other labels unchanged
std::string pretty_label(const std::string& label);

} // namespace pack
