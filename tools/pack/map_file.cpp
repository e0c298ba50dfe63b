// map_file.cpp - parsing GNU ld map files (map_file.h).
#include "map_file.h"

#include "pe.h"

#include <algorithm>
#include <cstdlib>
#include <cxxabi.h>
#include <fstream>
#include <sstream>
#include <utility>

namespace pack {

// ".text$_Z3fooi /path/obj.o" -> ".text foo(int) (obj.o)"; other labels unchanged
std::string pretty_label(const std::string& l)
{
    std::string name = l, rest;
    size_t sp = l.find(' ');
    if (sp != std::string::npos) {
        name = l.substr(0, sp);
        rest = l.substr(sp + 1);
    }
    size_t d = name.find('$');
    std::string sec = d == std::string::npos ? "" : name.substr(0, d);
    std::string sym = d == std::string::npos ? name : name.substr(d + 1);
    if (sym.compare(0, 2, "_Z") == 0) {
        int st = 0;
        char* dm = abi::__cxa_demangle(sym.c_str(), nullptr, nullptr, &st);
        if (dm && st == 0) sym = dm;
        free(dm);
    } else if (d == std::string::npos)
        return l;
    size_t slash = rest.find_last_of('/');
    if (slash != std::string::npos) rest = rest.substr(slash + 1);
    return (sec.empty() ? "" : sec + " ") + sym + (rest.empty() ? "" : " (" + rest + ")");
}

std::vector<Symbol> parse_map(const std::string& path)
{
    std::ifstream in(path);
    if (!in) refuse("cannot read map file %s", path.c_str());
    std::string line;
    bool on = false;
    struct Chunk {
        uint32_t addr, size;
        std::string label;
    };
    std::vector<Chunk> chunks;
    std::vector<std::pair<uint32_t, std::string>> syms;
    std::string pending; // section name on its own line (long names wrap)
    while (std::getline(in, line)) {
        if (!on) {
            if (line.find("Linker script and memory map") != std::string::npos) on = true;
            continue;
        }
        std::istringstream ss(line);
        std::vector<std::string> t;
        std::string w;
        while (ss >> w) t.push_back(w);
        if (t.empty()) continue;
        auto hex = [](const std::string& s, uint64_t& v) {
            if (s.size() < 3 || s[0] != '0' || s[1] != 'x') return false;
            char* e;
            v = strtoull(s.c_str() + 2, &e, 16);
            return *e == 0;
        };
        uint64_t a, b;
        if (line[0] == ' ' && t[0][0] == '.' && t.size() == 1) {
            pending = t[0];
            continue;
        }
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
        if (line[0] == ' ' && t.size() == 2 && hex(t[0], a) && !hex(t[1], b) &&
            t[1].find('=') == std::string::npos && t[1] != "." &&
            t[1].find('(') == std::string::npos)
            syms.push_back({(uint32_t)a, t[1]});
    }
    std::sort(chunks.begin(), chunks.end(),
              [](const Chunk& x, const Chunk& y) { return x.addr < y.addr; });
    std::sort(syms.begin(), syms.end());
    std::vector<Symbol> out;
    size_t si = 0;
    for (auto& c : chunks) {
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

} // namespace pack
