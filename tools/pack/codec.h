// codec.h - host-side driver around model.h: encode, decode, cost evaluation
// and the pack-time search of the context set and parameters of each part.
#pragma once
#include "model.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace pk {

static_assert(sizeof(PkModel) <= PK_MODEL_RESERVE, "PK_MODEL_RESERVE too small");

struct Part {
    uint32_t len;
    PkCfg cfg;
};

inline std::vector<uint8_t> cfg_bytes(const PkCfg& c)
{
    std::vector<uint8_t> v;
    v.push_back(c.n);
    for (int i = 0; i < c.n; i++) {
        v.push_back(c.mask[i]);
        v.push_back(c.sel[i]);
    }
    v.push_back(c.limit);
    v.push_back(c.lr);
    v.push_back(c.mix[0]);
    v.push_back(c.mix[1]);
    v.push_back(c.mml);
    v.push_back(c.flags);
    return v;
}

inline uint32_t mem_size(uint32_t tbits, uint32_t total)
{
    return PK_MODEL_RESERVE + PK_MEM_FIXED + PK_MEM_HT(tbits) + total + 64;
}

// hash table size: no collision check, so keep the load low (2^24 slots = 64 MB at most;
// the intro's 41 KB get 2^24: 48 bytes smaller than with 2^23, and stage 2 frees it all)
inline uint32_t choose_tbits(uint32_t total)
{
    uint32_t b = 16;
    while (b < 24 && (1u << b) < total * 8u * 32u) b++;
    return b;
}

struct Mem {
    std::unique_ptr<uint8_t[]> p;
    explicit Mem(size_t n) : p(new uint8_t[n]()) {}
};

// defaults: what a greedy search over { byte mask, structural values } pairs found for
// the intro's code and data (they carry over to intro-test.exe and the fixtures); the
// packer uses them as they are unless asked to search
inline PkCfg default_cfg(bool code)
{
    PkCfg c;
    memset(&c, 0, sizeof c);
    // { mask, sel }: sel bits are pk_byte_ctx's structural values (0 x86 state, 1 previous
    // opcode, 2 ModRM, 3 column, 4 word, 5 opcode before, 6 field and bytes left, 7 opcode)
    static const uint8_t CODE_MODELS[][2] = {
        {0x00, 0x41}, {0x04, 0x4D}, {0xA0, 0x27}, {0x00, 0x40}, {0x01, 0x40}, {0x02, 0x03}, {0x00, 0x44},
        {0x01, 0x41}, {0x0C, 0x61}, {0x00, 0x48}, {0x03, 0x00}, {0x00, 0x0B}, {0x00, 0x3E}};
    static const uint8_t DATA_MODELS[][2] = {
        {0x00, 0x08}, {0x01, 0x00}, {0x03, 0x00}, {0x02, 0x00}, {0x05, 0x10}, {0x07, 0x01}, {0xAA, 0x00},
        {0x88, 0x00}, {0x00, 0x10}, {0x01, 0x18}, {0x06, 0x00}, {0x09, 0x00}, {0xCC, 0x00}, {0x70, 0x00}};
    const uint8_t(*m)[2] = code ? CODE_MODELS : DATA_MODELS;
    c.n = code ? sizeof CODE_MODELS / 2 : sizeof DATA_MODELS / 2;
    for (int i = 0; i < c.n; i++) {
        c.mask[i] = m[i][0];
        c.sel[i] = m[i][1];
    }
    c.limit = code ? 127 : 30;
    c.lr = code ? 20 : 31;
    c.flags = code ? PK_F_X86OPS : 0;
    c.mix[0] = code ? 5 : 2;
    c.mix[1] = code ? 2 : 1;
    c.mml = code ? 6 : 5;
    return c;
}

static inline const float* cost_table()
{
    static float t[4097];
    static bool init = false;
    if (!init) {
        for (int i = 1; i <= 4096; i++) t[i] = (float)-std::log2(i / 4096.0);
        t[0] = 12.0f;
        init = true;
    }
    return t;
}

// -log2(i / 4096) in 1/65536 bit: the search compares integers, so its choices do not depend
// on float summation order (and so never on the compiler or the machine).
constexpr uint64_t BIT_ONE = 65536;
static inline const uint32_t* fixed_cost_table()
{
    static uint32_t t[4097];
    static bool init = false;
    if (!init) {
        for (int i = 1; i <= 4096; i++)
            t[i] = (uint32_t)std::lround(-std::log2(i / 4096.0) * BIT_ONE);
        t[0] = 12 * BIT_ONE;
        init = true;
    }
    return t;
}

// Encode the concatenated parts of data. cost (optional) gets bits per byte.
inline std::vector<uint8_t> encode(const uint8_t* data, const std::vector<Part>& parts,
                                   uint32_t tbits, std::vector<float>* cost = nullptr)
{
    uint32_t total = 0;
    for (auto& p : parts) total += p.len;
    Mem mem(mem_size(tbits, total));
    PkModel m;
    pk_init(&m, mem.p.get(), tbits);
    std::vector<uint8_t> out(total + total / 2 + 64);
    PkEnc e;
    pk_enc_init(&e, out.data(), (uint32_t)out.size());
    const float* ct = cost_table();
    if (cost) cost->assign(total, 0.0f);
    uint32_t pos = 0;
    for (size_t k = 0; k < parts.size(); k++) {
        pk_part(&m, &parts[k].cfg, (uint32_t)k);
        for (uint32_t i = 0; i < parts[k].len; i++, pos++) {
            int c = data[pos];
            float bits = 0;
            for (int j = 7; j >= 0; j--) {
                int y = c >> j & 1;
                int p = pk_predict(&m);
                bits += ct[y ? p : 4096 - p];
                pk_enc_bit(&e, p, y);
                pk_update(&m, y);
            }
            if (cost) (*cost)[pos] = bits;
        }
    }
    pk_enc_flush(&e);
    out.resize(e.len);
    // the decoder reads zeros past the end: trailing zero bytes are free
    while (!out.empty() && out.back() == 0) out.pop_back();
    return out;
}

inline std::vector<uint8_t> decode(const uint8_t* comp, size_t clen, const std::vector<Part>& parts,
                                   uint32_t tbits)
{
    uint32_t total = 0;
    for (auto& p : parts) total += p.len;
    Mem mem(mem_size(tbits, total));
    PkModel m;
    pk_init(&m, mem.p.get(), tbits);
    PkDec d;
    pk_dec_init(&d, comp, (uint32_t)clen);
    for (size_t k = 0; k < parts.size(); k++) {
        pk_part(&m, &parts[k].cfg, (uint32_t)k);
        pk_decode(&m, &d, parts[k].len);
    }
    return std::vector<uint8_t>(m.buf, m.buf + total);
}

// Cost in bits of data[start, start+len) coded alone with cfg (history before
// start is visible to the contexts, the tables start empty).
struct Evaluator {
    const uint8_t* data;
    uint32_t start, len, tbits;
    Mem mem;
    Evaluator(const uint8_t* d, uint32_t s, uint32_t l, uint32_t tb)
        : data(d), start(s), len(l), tbits(tb), mem(mem_size(tb, s + l))
    {}
    uint64_t operator()(const PkCfg& c)
    {
        memset(mem.p.get(), 0, mem_size(tbits, start + len));
        PkModel m;
        pk_init(&m, mem.p.get(), tbits);
        memcpy(m.buf, data, start);
        m.pos = start;
        pk_part(&m, &c, 0);
        const uint32_t* ct = fixed_cost_table();
        uint64_t bits = 0;
        for (uint32_t i = 0; i < len; i++) {
            int ch = data[start + i];
            for (int j = 7; j >= 0; j--) {
                int y = ch >> j & 1;
                int p = pk_predict(&m);
                bits += ct[y ? p : 4096 - p];
                pk_update(&m, y);
            }
        }
        return bits;
    }
};

// Greedy search (Crinkler-style): coordinate descent on the parameters, drop masks
// that do not help, toggle the x86 context, add masks that help; up to 3 rounds or
// max_evals codings of the part. Deterministic: the same input and budget give the same
// config on any machine at any load (no clock, integer costs, a fixed candidate order).
inline PkCfg search(const uint8_t* data, uint32_t start, uint32_t len, PkCfg best, uint32_t tbits,
                    int max_evals, bool verbose, uint64_t* best_bits = nullptr)
{
    auto t0 = std::chrono::steady_clock::now(); // for the verbose line only
    Evaluator ev(data, start, len, tbits);
    uint64_t bc = ev(best);
    int evals = 1;
    auto spent = [&] { return evals >= max_evals; };
    auto tryc = [&](const PkCfg& c) {
        uint64_t v = ev(c);
        evals++;
        if (v + BIT_ONE / 2 < bc) { // at least half a bit better: no flip-flop on noise
            bc = v;
            best = c;
            return true;
        }
        return false;
    };
    if (max_evals > 1 && len > 0) {
        // masks in an order that puts the likely useful ones first
        std::vector<uint8_t> cand;
        static const uint8_t FIRST_MASKS[] = {
            0x01, 0x03, 0x07, 0x0F, 0x1F, 0x3F, 0x7F, 0xFF, 0x02, 0x04, 0x08, 0x05, 0x06,
            0x0C, 0x0A, 0x09, 0x0B, 0x0D, 0x0E, 0x10, 0x11, 0x12, 0x18, 0x30, 0x88, 0x44,
            0x22, 0x80, 0x40, 0x20, 0x00, 0x81, 0x83, 0x8F, 0xF0, 0xCC, 0x33, 0x55, 0xAA};
        bool seen[256] = {};
        for (uint8_t x : FIRST_MASKS) {
            cand.push_back(x);
            seen[x] = true;
        }
        for (int i = 0; i < 256; i++) {
            int r = 0;
            for (int b = 0; b < 8; b++) r |= (i >> b & 1) << (7 - b);
            if (!seen[r]) {
                cand.push_back((uint8_t)r);
                seen[r] = true;
            }
        }
        bool improved = true;
        for (int round = 0; improved && round < 3; round++) {
            improved = false;
            // parameters
            static const uint8_t LIMITS[] = {6, 10, 14, 20, 30, 45, 70, 100, 127}; // n has 7 bits
            static const uint8_t RATES[] = {3, 5, 8, 11, 14, 18, 24, 31, 40, 48};
            static const uint8_t MIX_SELECTORS[] = {0, 1, 2, 3, 4, 5};
            static const uint8_t MATCH_LENGTHS[] = {0, 4, 5, 6, 8, 12, 16};
            for (uint8_t v : LIMITS) {
                if (spent()) break;
                PkCfg c = best;
                c.limit = v;
                improved |= tryc(c);
            }
            for (uint8_t v : RATES) {
                if (spent()) break;
                PkCfg c = best;
                c.lr = v;
                improved |= tryc(c);
            }
            for (uint8_t v : MIX_SELECTORS) {
                if (spent()) break;
                PkCfg c = best;
                c.mix[0] = v;
                improved |= tryc(c);
            }
            for (uint8_t v : MIX_SELECTORS) {
                if (spent()) break;
                PkCfg c = best;
                c.mix[1] = v;
                improved |= tryc(c);
            }
            {
                PkCfg c = best;
                c.mix[1] = 0xFF;
                if (!spent()) improved |= tryc(c);
            }
            for (uint8_t v : MATCH_LENGTHS) {
                if (spent()) break;
                PkCfg c = best;
                c.mml = v;
                improved |= tryc(c);
            }
            // drop
            for (int i = 0; i < best.n && !spent(); i++) {
                PkCfg c = best;
                for (int j = i; j + 1 < c.n; j++) {
                    c.mask[j] = c.mask[j + 1];
                    c.sel[j] = c.sel[j + 1];
                }
                c.n--;
                if (tryc(c)) {
                    improved = true;
                    i--;
                }
            }
            // structural values in or out of each model's context
            for (int i = 0; i < best.n && !spent(); i++)
                for (int k = 0; k < 8 && !spent(); k++) {
                    PkCfg c = best;
                    c.sel[i] ^= (uint8_t)(1 << k);
                    improved |= tryc(c);
                }
            // add: byte masks alone, then structural values with no byte or the last one
            auto add = [&](uint8_t mk, uint8_t sl) {
                for (int i = 0; i < best.n; i++)
                    if (best.mask[i] == mk && best.sel[i] == sl) return;
                if (best.n >= PK_MAXM) return;
                PkCfg c = best;
                c.mask[c.n] = mk;
                c.sel[c.n] = sl;
                c.n++;
                improved |= tryc(c);
            };
            for (uint8_t mk : cand) {
                if (spent()) break;
                add(mk, 0);
            }
            for (int sl = 1; sl < 256 && !spent(); sl++) add(0x00, (uint8_t)sl);
            for (int sl = 1; sl < 256 && !spent(); sl++) add(0x01, (uint8_t)sl);
        }
    }
    if (verbose)
        fprintf(stderr, "  search: %u bytes, %d evals in %.1fs: %.0f bytes\n", len, evals,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                (double)bc / BIT_ONE / 8);
    if (best_bits) *best_bits = bc;
    return best;
}

} // namespace pk
