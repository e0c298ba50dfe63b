// Native unit tests of the packer model (tools/pack/model.h, the same source
// the stub decoder is built from): round trips on a corpus, x86 filter
// forward/inverse symmetry on random inputs, and the report's cost accounting.
#include "codec.h"
#include "pack_stage2.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

using Bytes = std::vector<uint8_t>;

namespace {

// synthetic x86: every call/jump form, with in-image and out-of-image targets
Bytes synth_x86(uint32_t n, uint32_t seed)
{
    std::mt19937 rng(seed);
    Bytes b;
    auto rel = [&](uint32_t ip_after) {
        uint32_t t = rng() % 4 == 0 ? rng() : rng() % (n + 64); // mostly in range
        uint32_t r = t - ip_after;
        for (int i = 0; i < 4; i++) b.push_back((uint8_t)(r >> (8 * i)));
    };
    while (b.size() + 8 < n) {
        switch (rng() % 10) {
        case 0:
            b.push_back(0xE8);
            rel((uint32_t)b.size() + 4);
            break; // call rel32
        case 1:
            b.push_back(0xE9);
            rel((uint32_t)b.size() + 4);
            break; // jmp rel32
        case 2:
            b.push_back(0x0F);
            b.push_back((uint8_t)(0x80 + rng() % 16));
            rel((uint32_t)b.size() + 4);
            break; // jcc rel32
        case 3:
            b.push_back((uint8_t)(0x70 + rng() % 16));
            b.push_back((uint8_t)rng());
            break; // jcc rel8
        case 4:
            b.push_back(0xEB);
            b.push_back((uint8_t)rng());
            break; // jmp rel8
        case 5:
            b.push_back(0xFF);
            b.push_back(0x15);
            for (int i = 0; i < 4; i++) b.push_back((uint8_t)rng());
            break; // call [abs]
        case 6:
            b.push_back(0xFF);
            b.push_back((uint8_t)(0xD0 + rng() % 8));
            break; // call reg
        case 7: b.push_back(0xC3); break;
        case 8:
            b.push_back(0x8B);
            b.push_back(0x45);
            b.push_back((uint8_t)(rng() % 32 * 4));
            break;
        default:
            b.push_back(0x55);
            b.push_back(0x89);
            b.push_back(0xE5);
            break;
        }
    }
    while (b.size() < n) b.push_back(0xE8); // truncated operands at the end
    return b;
}

std::vector<std::pair<std::string, Bytes>> corpus()
{
    std::vector<std::pair<std::string, Bytes>> c;
    c.push_back({"empty", {}});
    c.push_back({"one", {0x42}});
    c.push_back({"zeros", Bytes(20000, 0)});
    std::mt19937 rng(1);
    Bytes r(8000);
    for (auto& x : r) x = (uint8_t)rng();
    c.push_back({"random", r});
    std::string t;
    for (int i = 0; t.size() < 12000; i++)
        t += "The packer compresses the intro; line " + std::to_string(i * 7 % 113) +
             " of the text.\n";
    c.push_back({"text", Bytes(t.begin(), t.end())});
    c.push_back({"pe", Bytes(pack_stub_bin, pack_stub_bin + sizeof pack_stub_bin)});
    c.push_back({"x86", synth_x86(30000, 7)});
    return c;
}

void roundtrip(const Bytes& in, bool code, bool x86)
{
    Bytes s = in;
    if (x86) pk_x86(s.data(), (uint32_t)s.size(), 0x1000, (uint32_t)s.size() + 0x1000, 0);
    uint32_t tb = pk::choose_tbits((uint32_t)s.size());
    std::vector<pk::Part> parts;
    // two parts when there is enough data, to exercise part switching
    if (s.size() > 100) {
        parts.push_back({(uint32_t)s.size() / 3, pk::default_cfg(code)});
        parts.push_back({(uint32_t)s.size() - (uint32_t)s.size() / 3, pk::default_cfg(!code)});
        parts[1].cfg.mix[1] = 0xFF;
        parts[1].cfg.sel[0] ^= 0x05; // structural values the other kind of part does not use
        parts[1].cfg.sel[2] ^= 0x18;
    } else
        parts.push_back({(uint32_t)s.size(), pk::default_cfg(code)});
    std::vector<float> cost;
    Bytes comp = pk::encode(s.data(), parts, tb, &cost);
    Bytes back = pk::decode(comp.data(), comp.size(), parts, tb);
    if (x86) pk_x86(back.data(), (uint32_t)back.size(), 0x1000, (uint32_t)back.size() + 0x1000, 1);
    ASSERT_EQ(back, in);
    double bits = 0;
    for (float f : cost) bits += f;
    // the arithmetic coder stays within 0.2% + a few bytes of the model's cost
    EXPECT_LE((double)comp.size(), bits / 8 * 1.002 + 16);
    EXPECT_GE((double)comp.size() + 8, bits / 8 * 0.98);
}

} // namespace

TEST(PackModel, CorpusRoundTrip)
{
    for (auto& e : corpus()) {
        SCOPED_TRACE(e.first);
        roundtrip(e.second, e.first == "x86" || e.first == "pe", false);
    }
}

TEST(PackModel, CorpusRoundTripX86Filter)
{
    for (auto& e : corpus()) {
        SCOPED_TRACE(e.first);
        roundtrip(e.second, true, true);
    }
}

TEST(PackModel, Compresses)
{
    auto c = corpus();
    for (auto& e : c) {
        if (e.first != "zeros" && e.first != "text") continue;
        std::vector<pk::Part> parts{{(uint32_t)e.second.size(), pk::default_cfg(false)}};
        Bytes comp = pk::encode(e.second.data(), parts, 18);
        EXPECT_LT(comp.size(), e.second.size() / 8) << e.first;
    }
}

TEST(PackModel, SearchedConfigRoundTrip)
{
    Bytes s = synth_x86(6000, 3);
    uint64_t bits = 0, bits2 = 0, bits0 = 0;
    PkCfg c =
        pk::search(s.data(), 0, (uint32_t)s.size(), pk::default_cfg(true), 18, 60, false, &bits);
    Bytes cb = pk::cfg_bytes(c);
    // deterministic: the same budget finds the same config; never worse than the start
    PkCfg again =
        pk::search(s.data(), 0, (uint32_t)s.size(), pk::default_cfg(true), 18, 60, false, &bits2);
    EXPECT_EQ(pk::cfg_bytes(again), cb);
    EXPECT_EQ(bits, bits2);
    pk::search(s.data(), 0, (uint32_t)s.size(), pk::default_cfg(true), 18, 1, false, &bits0);
    EXPECT_LE(bits, bits0);
    PkCfg c2;
    ASSERT_EQ(pk_cfg_parse(&c2, cb.data()), (int)cb.size());
    std::vector<pk::Part> parts{{(uint32_t)s.size(), c2}};
    Bytes comp = pk::encode(s.data(), parts, 18);
    EXPECT_EQ(pk::decode(comp.data(), comp.size(), parts, 18), s);
}

TEST(PackX86Filter, RandomSymmetry)
{
    std::mt19937 rng(12345);
    auto t0 = std::chrono::steady_clock::now();
    int iters = 0;
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 2.0 &&
           iters < 20000) {
        uint32_t n = rng() % 600;
        Bytes b(n);
        int kind = rng() % 3;
        for (auto& x : b) {
            uint32_t r = rng();
            // dense opcodes so that overlapping and truncated forms occur
            x = kind == 0 ? (uint8_t)r
                          : (r % 4 == 0   ? 0xE8
                             : r % 4 == 1 ? 0x0F
                             : r % 4 == 2 ? (uint8_t)(0x80 + r % 16)
                                          : (uint8_t)(r >> 8));
        }
        uint32_t rva = rng() % 3 == 0 ? rng() : rng() % 0x10000;
        uint32_t image_size = (rng() % 2 ? rva + n + rng() % 0x10000 : rng()) & 0x7FFFFFFF;
        Bytes f = b;
        pk_x86(f.data(), n, rva, image_size, 0);
        pk_x86(f.data(), n, rva, image_size, 1);
        ASSERT_EQ(f, b) << "iteration " << iters << " rva " << rva << " image_size " << image_size;
        iters++;
    }
    EXPECT_GT(iters, 100);
}

TEST(PackX86Filter, CallsBecomeAbsolute)
{
    // call to RVA 0x1234 from RVA 0x1000 and 0x2000: the same 4 bytes after the filter
    Bytes b{0xE8, 0, 0, 0, 0};
    uint32_t rel = 0x1234 - 0x1005;
    for (int i = 0; i < 4; i++) b[1 + i] = (uint8_t)(rel >> (8 * i));
    pk_x86(b.data(), 5, 0x1000, 0x10000, 0);
    EXPECT_EQ(b, (Bytes{0xE8, 0x34, 0x12, 0x00, 0x00}));
    Bytes j{0x0F, 0x85, 0, 0, 0, 0};
    rel = 0x1234 - 0x2006;
    for (int i = 0; i < 4; i++) j[2 + i] = (uint8_t)(rel >> (8 * i));
    pk_x86(j.data(), 6, 0x2000, 0x10000, 0);
    EXPECT_EQ(j, (Bytes{0x0F, 0x85, 0x34, 0x12, 0x00, 0x00}));
}

// the stage-1 model (what stage1.asm implements) round-trips the stage-2 stub
TEST(PackStage1, RoundTrip)
{
    Bytes s(pack_stub_bin, pack_stub_bin + sizeof pack_stub_bin);
    std::vector<uint16_t> t(PK_S1_ENTRIES, 0);
    Bytes out(s.size() * 2 + 64);
    PkEnc e;
    pk_enc_init(&e, out.data(), (uint32_t)out.size());
    uint32_t c1 = 0;
    for (uint8_t c : s) {
        uint32_t c0 = 1;
        for (int j = 7; j >= 0; j--) {
            int y = c >> j & 1, p = pk_s1_p(t.data(), c1 << 8 | c0);
            ASSERT_GT(p, 0);
            ASSERT_LT(p, 4096);
            pk_enc_bit(&e, p, y);
            pk_s1_update(t.data(), c1 << 8 | c0, y);
            c0 = c0 << 1 | (uint32_t)y;
        }
        c1 = c;
    }
    pk_enc_flush(&e);
    out.resize(e.len);
    EXPECT_LT(out.size(), s.size());
    std::fill(t.begin(), t.end(), 0);
    PkDec d;
    pk_dec_init(&d, out.data(), (uint32_t)out.size());
    c1 = 0;
    for (size_t i = 0; i < s.size(); i++) {
        uint32_t c0 = 1;
        while (c0 < 256) {
            int y = pk_dec_bit(&d, pk_s1_p(t.data(), c1 << 8 | c0));
            pk_s1_update(t.data(), c1 << 8 | c0, y);
            c0 = c0 << 1 | (uint32_t)y;
        }
        ASSERT_EQ((uint8_t)c0, s[i]) << "byte " << i;
        c1 = c0 & 255;
    }
}

namespace {

// a model over a zeroed arena, in a part with the default config of code or data
struct ModelFixture {
    static constexpr uint32_t TB = 16;
    pk::Mem mem{pk::mem_size(TB, 4096)};
    PkModel m{};
    explicit ModelFixture(bool code)
    {
        pk_init(&m, mem.p.get() + PK_MODEL_RESERVE, TB);
        PkCfg c = pk::default_cfg(code);
        pk_part(&m, &c, 0);
    }
    // feed byte c through predict/update, as the coder does
    void feed(uint8_t c)
    {
        for (int j = 7; j >= 0; j--) {
            pk_predict(&m);
            pk_update(&m, c >> j & 1);
        }
    }
};

} // namespace

// a slot whose check is another context's starts over: p = 1/2, n = 0, no bits seen
TEST(PackModel, SlotOfAnotherContextStartsOver)
{
    ModelFixture f(false);
    uint32_t n = f.m.cfg.n;
    pk_predict(&f.m);
    uint32_t j = f.m.idx[0], ck = f.m.chk[0];
    ASSERT_EQ(f.m.ht[j], ck << 9); // never seen: what a reset gives
    // a confident, well-known slot with the right check is used as it is
    uint32_t known = (0xF000u ^ 0x8000u) << 16 | ck << 9 | 1u << 8 | 1u << 7 | 20;
    f.m.ht[j] = known;
    pk_predict(&f.m);
    EXPECT_EQ(f.m.ht[j], known);
    EXPECT_GT(f.m.x[0], 600);           // stretch of p = 0.94
    EXPECT_EQ(f.m.x[n + 2], 1);         // newness: 256 >> 8
    EXPECT_EQ(f.m.x[2 * n + 2], 256);   // the last bit seen was 1
    EXPECT_EQ(f.m.x[3 * n + 2], 128);   // and the one before
    // the same slot with another check: it is someone else's
    f.m.ht[j] = known ^ 1u << 9;
    pk_predict(&f.m);
    EXPECT_EQ(f.m.ht[j], ck << 9);
    EXPECT_EQ(f.m.x[n + 2], 256);
    EXPECT_EQ(f.m.x[2 * n + 2], 0);
    EXPECT_EQ(f.m.x[3 * n + 2], 0);
    EXPECT_LT(std::abs(f.m.x[0]), 8);   // p = 1/2
}

// the last two bits seen in a context are kept in its slot, newest in bit 8
TEST(PackModel, SlotKeepsTheLastTwoBits)
{
    ModelFixture f(false);
    uint32_t n = f.m.cfg.n;
    int y[3] = {1, 0, 1};
    for (int k = 0; k < 3; k++) {
        // the same context every time: the first bit of a byte after the same bytes
        f.m.c0 = 1;
        f.m.bits = 0;
        pk_predict(&f.m);
        uint32_t s = f.m.ht[f.m.idx[0]];
        if (k >= 1) EXPECT_EQ(f.m.x[2 * n + 2], y[k - 1] ? 256 : -256) << k;
        if (k >= 2) EXPECT_EQ(f.m.x[3 * n + 2], y[k - 2] ? 128 : -128) << k;
        EXPECT_EQ(PK_SLOT_N(s), (uint32_t)k);
        pk_update(&f.m, y[k]);
        s = f.m.ht[f.m.idx[0]];
        EXPECT_EQ(s >> 8 & 1, (uint32_t)y[k]);
        if (k >= 1) EXPECT_EQ(s >> 7 & 1, (uint32_t)y[k - 1]);
    }
}

// PK_F_X86OPS: in an immediate, structural value 3 is the byte last seen in the same field
// of the same opcode; in a part without it, the column
TEST(PackModel, OperandHistory)
{
    for (bool code : {true, false}) {
        SCOPED_TRACE(code ? "code" : "data");
        ModelFixture f(code);
        ASSERT_EQ(f.m.cfg.flags & PK_F_X86OPS, code ? PK_F_X86OPS : 0);
        const uint8_t mov1[] = {0xB8, 0x11, 0x22, 0x33, 0x44}; // mov eax, 0x44332211
        const uint8_t mov2[] = {0xB8, 0x55};
        for (uint8_t c : mov1) f.feed(c);
        f.feed(0x90); // nop
        for (uint8_t c : mov2) f.feed(c);
        // the next byte is the second byte of mov2's immediate (kind 5): mov1 had 0x22 there
        ASSERT_EQ(f.m.xk, 5);
        if (code)
            EXPECT_EQ(f.m.xv[3], 0x22u | 0x100 | 5u << 9);
        else
            EXPECT_EQ(f.m.xv[3], f.m.pos & 3);
        f.feed(0x66);
        f.feed(0x77);
        f.feed(0x88);
        EXPECT_EQ(f.m.xk, 0); // an opcode is next: no operand history
        if (code) EXPECT_EQ(f.m.xv[3], 0u);
    }
}
