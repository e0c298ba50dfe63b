/* model.h - the ONE source of truth for the packer's compression model.
 *
 * Plain C99, integer arithmetic only.  The host encoder and decoder (pack,
 * the tests) compile it; the packed exe's decoder is stage2.asm, a hand
 * translation of the decoder half of this file that must make bit-identical
 * predictions (README: "Stage 2 in assembly").  Any change to the decoder
 * side here must be made there too; the Wine tests (pack_wine:
 * WineFixtures, StubCorpus; wine_*) run the real stub on packed files.
 * PK_OP1, PK_OP2 and the squash knots are copied into the stub by pack.
 *
 * Pieces:
 *   - x86 filter: E8/E9/0F8x rel32 -> absolute RVA (interval rotation, so it
 *     is a bijection decided only by opcode bytes).
 *   - x86 parser: an instruction-length decoder that tracks the instruction's
 *     structure (field kind, bytes left, opcode, ModRM, the two previous
 *     opcodes); with the column and a word hash these are the "structural
 *     values" a context may contain.
 *   - context-mixing bit model: up to PK_MAXM hashed context models, each a
 *     Crinkler-style byte mask over the previous 8 bytes plus a mask over the
 *     8 structural values, plus a match model.  Slots carry a check (a slot of
 *     another context starts over) and the last two bits seen.  Each context
 *     model gives the mixers four inputs: its prediction, how new its context
 *     is (256 >> n) and those two bits.  Two logistic mixers (weight sets
 *     picked by a small context), a final mixer of the two, then two APMs
 *     (order 0, and by the opcode).
 *   - carry-less 32-bit binary arithmetic coder (decoder always; encoder
 *     unless PK_DECODER_ONLY).
 *   - the stage-1 model that unpacks the stage-2 stub (stage1.asm).
 *
 * The config of a part is 7 + 2n bytes (see pk_cfg_parse).
 */
#ifndef PK_MODEL_H
#define PK_MODEL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifndef PK_API
#define PK_API static __attribute__((unused))
#endif

#define PK_MAXM    16                /* context models per part */
#define PK_NIN     (4 * PK_MAXM + 2) /* per model: prediction, newness, last two bits; match, bias */
#define PK_MIXSETS 256
#define PK_MTBITS  18 /* match-model hash table: 2^18 positions */

typedef struct {
    uint8_t n;             /* number of context models */
    uint8_t mask[PK_MAXM]; /* bit k: byte at distance k+1 is in the context */
    uint8_t sel[PK_MAXM];  /* bit k: structural value k is in the context (pk_byte_ctx) */
    uint8_t limit;         /* counter adaptation limit (n saturates here), 1..255 */
    uint8_t lr;            /* mixer learning rate, 1..48 */
    uint8_t mix[2];        /* mixer context selectors; mix[1]==0xFF: one mixer */
    uint8_t mml;           /* match min length (0: no match model) */
    uint8_t flags;         /* PK_F_X86OPS: structural value 3 is the operand history */
} PkCfg;

/* the part is x86 code: structural value 3 is the last byte seen in the same operand field
 * (opcode, ModRM, field, bytes left) instead of the column */
#define PK_F_X86OPS 1

/* Serialized: n, { mask, sel }[n], limit, lr, mix0, mix1, mml, flags. Returns bytes used. */
PK_API int pk_cfg_parse(PkCfg* c, const uint8_t* p)
{
    int i, n = p[0];
    c->n = (uint8_t)n;
    for (i = 0; i < n; i++) {
        c->mask[i] = p[1 + 2 * i];
        c->sel[i] = p[2 + 2 * i];
    }
    p += 1 + 2 * n;
    c->limit = p[0];
    c->lr = p[1];
    c->mix[0] = p[2];
    c->mix[1] = p[3];
    c->mml = p[4];
    c->flags = p[5];
    return 2 * n + 7;
}

/* ---------------------------------------------------------------- x86 filter */

/* Rotation by ip of the interval [-ip, image_size) (mod 2^32): in-image targets of a
 * rel32 become their absolute RVA; everything else keeps its value or moves
 * within the interval, so the map is a bijection and the inverse decides the
 * same way (the decision only reads opcode bytes, which are never changed).
 * image_size must be < 2^31; operands at ip >= image_size stay as they are.  The result stays
 * little-endian: with the x86 parser context that codes 3.5% smaller than
 * big-endian on the intro (which in turn loses to no filter at all). */
PK_API void pk_x86(uint8_t* b, uint32_t n, uint32_t rva, uint32_t image_size, int inverse)
{
    uint32_t i = 0;
    while (i + 5 <= n) {
        uint32_t k = 0, x, ip, t;
        uint8_t op = b[i];
        if (op == 0xE8 || op == 0xE9)
            k = 1;
        else if (op == 0x0F && i + 6 <= n && (b[i + 1] & 0xF0) == 0x80)
            k = 2;
        if (!k) {
            i++;
            continue;
        }
        i += k;
        ip = rva + i + 4;
        x = b[i] | (uint32_t)b[i + 1] << 8 | (uint32_t)b[i + 2] << 16 | (uint32_t)b[i + 3] << 24;
        t = x + ip;
        if (ip < image_size && t < image_size + ip) {
            if (!inverse)
                t = t < image_size ? t + ip : t - image_size;
            else
                t = t >= ip ? t - ip : t + image_size;
            x = t - ip;
            b[i] = (uint8_t)x;
            b[i + 1] = (uint8_t)(x >> 8);
            b[i + 2] = (uint8_t)(x >> 16);
            b[i + 3] = (uint8_t)(x >> 24);
        }
        i += 4;
    }
}

/* ------------------------------------------------------------------ model */

typedef struct {
    /* (stage2.asm keeps its own layout of this state) */
    uint32_t* ht; /* 2^tbits slots, see PK_SLOT_* */
    uint32_t* mt; /* match table */
    int32_t* w;   /* 2 mixers * PK_MIXSETS * PK_NIN */
    int16_t* st;  /* stretch, 4096 */
    uint16_t* apm; /* final APMs: 256 rows by c0, then 65536 by c0 and the opcode's low byte;
                      33 knots each (16-bit probabilities) */
    int32_t* fw;   /* final mixer: 256 sets (by c0) x 4 weights (two mixers, bias, unused) */
    uint8_t* opb;  /* operand history: 65536 bytes */
    uint8_t* buf; /* history; buf[-8..-1] must be readable zeros */
    uint32_t tbits;
    uint32_t salt;
    uint32_t pos;                       /* bytes done in buf */
    uint32_t c0, c1, bits;              /* partial byte with leading 1, last byte, bits done */
    uint32_t xs;                        /* x86 context: field kind, bytes left, opcode */
    uint32_t xop;                       /* x86 parser: opcode (0x1xx after 0F) */
    uint8_t xk, xrem, ximm, xo16, xmod; /* field kind, bytes left, pending imm, 66, mod */
    uint32_t xprev, xprev2; /* x86 parser: the opcodes of the two previous instructions */
    uint32_t xmodrm;        /* ... this instruction's ModRM | 0x100 (0 before it) */
    uint32_t word;          /* hash of the run of [A-Za-z0-9_] bytes before (0 after others) */
    uint32_t xv[8];         /* the structural values of the byte to come (pk_byte_ctx) */
    int32_t nin;
    int32_t dot[3], pm[2]; /* mixer outputs (stretch / prob); dot[2] = 256, the bias: dot is
                              the final mixer's input vector */
    uint32_t wset[2];
    uint32_t mptr, mlen, mbit, midx; /* match model */
    uint32_t aidx, aidx2;            /* the APM knots the last prediction updates */
    uint32_t fset;                   /* final mixer: weight set */
    int32_t fp;                      /* final mixer: probability (squash of its output) */
    uint32_t okey;                   /* operand history: the next byte's entry */
    PkCfg cfg;
    uint32_t h[PK_MAXM], idx[PK_MAXM], chk[PK_MAXM];
    int32_t x[PK_NIN];
    uint16_t msm[64]; /* match state map */
    uint16_t rt[256]; /* 65536/(n+1.5) */
} PkModel;

/* room in front of the arena: the stub keeps its model state there (stage2.asm, < 1 KB) */
#define PK_MODEL_RESERVE 2048

/* memory needed by pk_init for a history of nbuf bytes (bytes, 16-aligned parts) */
#define PK_MEM_HT(tb) ((uint32_t)4 << (tb))
#define PK_APM_ROWS (256 + 65536)
#define PK_APM_BYTES (PK_APM_ROWS * 33 * 2)
#define PK_FW_BYTES (256 * 4 * 4)
#define PK_OPB_BYTES 65536
#define PK_MEM_FIXED                                                                           \
    ((uint32_t)(4 << PK_MTBITS) + 2 * PK_MIXSETS * PK_NIN * 4 + 4096 * 2 + PK_APM_BYTES +     \
     PK_FW_BYTES + PK_OPB_BYTES + 16)

/* A slot of the counter table (32 bits):
 *   31..16 p ^ 0x8000: the probability of a 1 in 16 bits (zero memory: 1/2)
 *   15..9  check: 7 bits of another hash of the context; a slot whose check differs is
 *          someone else's and starts over (a 4-bit check already gave -110 bytes on the
 *          intro against none: a collision no longer looks like a well-known context)
 *   8      the last bit seen in the context, 7 the one before it
 *   6..0   n, the number of updates (up to the part's limit, at most 127) */
#define PK_SLOT_CHECK(s) ((s) >> 9 & 127)
#define PK_SLOT_N(s) ((s) & 127)

PK_API int pk_squash(int d)
{
    /* round(4096 / (1 + exp(-(i - 16) / 2))), clamped to 1..4095 */
    static const int16_t SQUASH_KNOTS[33] = {1,    2,    4,    6,    10,   17,   27,   45,   74,
                                             120,  194,  311,  488,  747,  1102, 1546, 2048, 2550,
                                             2994, 3349, 3608, 3785, 3902, 3976, 4022, 4051, 4069,
                                             4079, 4086, 4090, 4092, 4094, 4095};
    int w;
    if (d > 2047) return 4095;
    if (d < -2047) return 1;
    w = d & 127;
    d = (d >> 7) + 16;
    return (SQUASH_KNOTS[d] * (128 - w) + SQUASH_KNOTS[d + 1] * w + 64) >> 7;
}

/* mem: zeroed block of PK_MEM_FIXED + PK_MEM_HT(tbits) + nbuf + 8 bytes */
PK_API void pk_init(PkModel* m, uint8_t* mem, uint32_t tbits)
{
    int i, j, pi = 0;
    m->tbits = tbits;
    m->ht = (uint32_t*)mem;
    mem += PK_MEM_HT(tbits);
    m->mt = (uint32_t*)mem;
    mem += 4 << PK_MTBITS;
    m->w = (int32_t*)mem;
    mem += 2 * PK_MIXSETS * PK_NIN * 4;
    m->st = (int16_t*)mem;
    mem += 4096 * 2;
    m->apm = (uint16_t*)mem;
    mem += PK_APM_BYTES;
    m->fw = (int32_t*)mem;
    mem += PK_FW_BYTES;
    m->opb = mem;
    mem += PK_OPB_BYTES;
    m->buf = mem + 8;
    for (i = -2047; i <= 2047; i++) {
        int v = pk_squash(i);
        for (j = pi; j <= v; j++) m->st[j] = (int16_t)i;
        pi = v + 1;
    }
    for (j = pi; j < 4096; j++) m->st[j] = 2047;
    for (i = 0; i < 256; i++) m->rt[i] = (uint16_t)(131072 / (2 * i + 3));
    for (i = 0; i < 64; i++) m->msm[i] = 32768;
    /* every APM row starts as the identity: knot j = squash((j - 16) * 128) in 16 bits */
    for (i = 0; i < PK_APM_ROWS * 33; i++) m->apm[i] = (uint16_t)(pk_squash((i % 33 - 16) * 128) * 16);
    m->pos = 0;
    m->c1 = 0;
    m->mlen = 0;
    m->mptr = 0;
    m->xs = m->xk = m->xop = m->xrem = m->ximm = m->xo16 = m->xmod = 0;
    m->xprev = m->xprev2 = m->xmodrm = m->word = 0;
    m->okey = 0;
}

/* The hash of a context: bit k < 8 of mask16 takes the byte at distance k + 1, bit k >= 8
 * the structural value xv[k - 8]. */
static uint32_t pk_ctxhash(const uint8_t* b, const uint32_t* xv, uint32_t mask16, uint32_t seed)
{
    uint32_t h = seed, k;
    for (k = 0; k < 16; k++)
        if (mask16 >> k & 1)
            h = (h + (k < 8 ? b[-1 - (int)k] : xv[k - 8]) + 1 + (k << 8)) * 0x2F0B4C27u;
    return h ^ h >> 15;
}

/* The structural values a context may include (sel bit k: xv[k]):
 *   0 x86 state: field kind, bytes left (<= 7), opcode (0x1xx after 0F)
 *   1 the previous instruction's opcode      5 the one before it
 *   2 this instruction's ModRM | 0x100, or 0  3 the column: position & 3, or with
 *                                                PK_F_X86OPS in a displacement or immediate
 *                                                the operand history | 0x100 | kind << 9
 *   4 the word hash (text)                    6 field kind and bytes left alone
 *   7 the opcode alone */
static void pk_byte_ctx(PkModel* m)
{
    uint32_t i;
    const uint8_t* b = m->buf + m->pos;
    m->xv[0] = m->xs;
    m->xv[1] = m->xprev;
    m->xv[2] = m->xmodrm;
    /* operand history: which entry of opb this byte's field has (pk_update stores the byte there) */
    m->okey = ((m->xs * 0x9E3779B1u) ^ (m->xmodrm * 0x85EBCA6Bu)) >> 16;
    m->xv[3] = !(m->cfg.flags & PK_F_X86OPS) ? m->pos & 3
               : m->xk >= 4                   ? (uint32_t)m->opb[m->okey] | 0x100 | (uint32_t)m->xk << 9
                                              : 0;
    m->xv[4] = m->word;
    m->xv[5] = m->xprev2;
    m->xv[6] = m->xs >> 9;
    m->xv[7] = m->xs & 0x1FF;
    for (i = 0; i < m->cfg.n; i++) {
        uint32_t mask16 = m->cfg.mask[i] | (uint32_t)m->cfg.sel[i] << 8;
        m->h[i] = pk_ctxhash(b, m->xv, mask16, (m->salt + i) * 0x9E3779B1u + mask16);
    }
}

/* x86 instruction parser: tells the model which field the next byte is
 * (opcode, ModRM, SIB, displacement, immediate) and the current opcode.  It
 * only feeds contexts: a wrong table entry costs ratio, never correctness.
 * PK_OP1, a nibble per one-byte opcode (even opcode in the high nibble):
 * bit 3 = ModRM follows; bits 0-2 = immediate: 0 none, 1 imm8, 2 imm16,
 * 3 imm32 (imm16 after 66), 4 imm16+imm8, 5 far pointer, 6 moffs32;
 * 7 = prefix, 15 = 0F escape. */
static const uint8_t PK_OP1[128] = {
    0x88, 0x88, 0x13, 0x00, 0x88, 0x88, 0x13, 0x0F, 0x88, 0x88, 0x13, 0x00, 0x88, 0x88, 0x13, 0x00,
    0x88, 0x88, 0x13, 0x70, 0x88, 0x88, 0x13, 0x70, 0x88, 0x88, 0x13, 0x70, 0x88, 0x88, 0x13, 0x70,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x88, 0x77, 0x77, 0x3B, 0x19, 0x00, 0x00, 0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x11,
    0x9B, 0x99, 0x88, 0x88, 0x88, 0x88, 0x88, 0x88, 0x00, 0x00, 0x00, 0x00, 0x00, 0x50, 0x00, 0x00,
    0x66, 0x66, 0x00, 0x00, 0x13, 0x00, 0x00, 0x00, 0x11, 0x11, 0x11, 0x11, 0x33, 0x33, 0x33, 0x33,
    0x99, 0x20, 0x88, 0x9B, 0x40, 0x20, 0x01, 0x00, 0x88, 0x88, 0x11, 0x00, 0x88, 0x88, 0x88, 0x88,
    0x11, 0x11, 0x11, 0x11, 0x33, 0x51, 0x00, 0x00, 0x70, 0x77, 0x00, 0x88, 0x00, 0x00, 0x00, 0x88};
/* PK_OP2, 2 bits per 0F xx opcode: 0 none, 1 ModRM, 2 ModRM+imm8, 3 rel32 */
static const uint8_t PK_OP2[64] = {
    0x55, 0x00, 0x00, 0x44, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x00, 0x00, 0x00, 0x00,
    0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0xAA, 0x15, 0x55, 0x55,
    0xFF, 0xFF, 0xFF, 0xFF, 0x55, 0x55, 0x55, 0x55, 0x40, 0x06, 0x40, 0x56, 0x55, 0x55, 0x65, 0x55,
    0x65, 0x6A, 0x00, 0x00, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55};

static void pk_x86_parse(PkModel* m, uint32_t c)
{
    static const uint8_t IMM_SIZE[8] = {0, 1, 2, 4, 3, 6, 4, 0};
    uint32_t k = m->xk, f, n;
    if (k <= 1 || k == 6) {
        if (k == 0) {
            f = PK_OP1[c >> 1] >> (~c & 1) * 4 & 15;
            if (f != 7) { /* an instruction starts (not a prefix) */
                m->xprev2 = m->xprev;
                m->xprev = m->xop;
                m->xmodrm = 0;
            }
            if (f == 7) {
                if (c == 0x66) m->xo16 = 1;
                goto out;
            }
            if (f == 15) {
                m->xk = 1;
                goto out;
            }
            m->xop = c;
        } else if (k == 1) {
            m->xop = 0x100 | c;
            if ((c | 2) == 0x3A) {
                m->xk = 6;
                goto out;
            }
            f = (uint32_t) "\0\10\11\3"[PK_OP2[c >> 2] >> (c & 3) * 2 & 3];
        } else
            f = m->xop == 0x13A ? 9 : 8;
        n = IMM_SIZE[f & 7];
        if ((f & 7) == 3 && m->xo16) n = 2;
        if (f & 8) {
            m->ximm = (uint8_t)n;
            k = 2;
            n = 1;
        } else
            k = n ? 5 : 0;
    } else if (k <= 3) { /* ModRM or SIB: rm and SIB base share bits 0-2 */
        if (k == 2) {
            m->xmod = (uint8_t)(c >> 6);
            m->xmodrm = 0x100 | c;
            if ((m->xop & 0x1FE) == 0xF6 && (c & 0x30) == 0)
                m->ximm = m->xop == 0xF6 ? 1 : (m->xo16 ? 2 : 4);
            if (m->xmod != 3 && (c & 7) == 4) {
                k = 3;
                n = 1;
                goto set;
            }
        }
        n = m->xmod == 1 ? 1 : m->xmod == 2 ? 4 : (m->xmod == 0 && (c & 7) == 5) ? 4 : 0;
        if (n)
            k = 4;
        else {
            n = m->ximm;
            k = n ? 5 : 0;
        }
    } else { /* displacement or immediate bytes */
        n = m->xrem - 1;
        if (!n) {
            if (k == 4) {
                n = m->ximm;
                k = n ? 5 : 0;
            } else
                k = 0;
        }
    }
set:
    m->xk = (uint8_t)k;
    m->xrem = (uint8_t)n;
    if (!k) m->xo16 = 0;
out:
    m->xs = m->xk << 12 | (m->xrem > 7 ? 7 : m->xrem) << 9 | m->xop;
}

/* start a new part (the history continues; contexts are salted by part) */
PK_API void pk_part(PkModel* m, const PkCfg* c, uint32_t part)
{
    int32_t i;
    m->cfg = *c;
    m->salt = part * 0x51ED27u + 0x1234567u;
    m->nin = 4 * c->n + 2;
    /* predictions, match and bias start at 22000 (~0.34), the other inputs at 0 */
    for (i = 0; i < 2 * PK_MIXSETS * PK_NIN; i++) m->w[i] = i % PK_NIN < c->n + 2 ? 22000 : 0;
    /* the final mixer starts as the average of the two */
    for (i = 0; i < 256 * 4; i++) m->fw[i] = (i & 3) < 2 ? 32768 : 0;
    m->c0 = 1;
    m->bits = 0;
    m->mlen = 0;
    pk_byte_ctx(m);
}

static uint32_t pk_mixctx(PkModel* m, int sel)
{
    switch (sel) {
    case 1: return m->c0;
    case 2: return m->c1;
    case 3: return (m->mlen > 15 ? 15 : m->mlen) * 8 + m->bits;
    case 4: return m->bits * 32 + (m->c1 >> 3);
    case 5: return m->xk * 32 + m->bits * 4 + (m->xrem > 3 ? 3 : m->xrem);
    default: return 0;
    }
}

/* A mixer's output: sum((x w) >> 8) >> 8 clamped to +-2047 (|x| < 2^11, |w| < 2^20: 32-bit
 * products, a sum of < 2^7 terms of < 2^23) */
static int32_t pk_dot(const int32_t* x, const int32_t* w, uint32_t n)
{
    int32_t s = 0;
    uint32_t i;
    for (i = 0; i < n; i++) s += (x[i] * w[i]) >> 8;
    s >>= 8;
    return s > 2047 ? 2047 : s < -2047 ? -2047 : s;
}

/* w += (x err) >> 14, clamped to +-(2^20 - 1) */
static void pk_train(const int32_t* x, int32_t* w, uint32_t n, int32_t err)
{
    uint32_t i;
    for (i = 0; i < n; i++) {
        int32_t v = w[i] + ((x[i] * err) >> 14);
        w[i] = v > 0xFFFFF ? 0xFFFFF : v < -0xFFFFF ? -0xFFFFF : v;
    }
}

/* probability (12 bit, 1..4095) that the next bit is 1 */
PK_API int pk_predict(PkModel* m)
{
    uint32_t i, n = m->cfg.n, c;
    int32_t *x = m->x, k, nm = m->cfg.mix[1] == 0xFF ? 1 : 2, p;
    for (i = 0; i < n; i++) {
        uint32_t hc = m->h[i] + m->c0, j = (hc * 0x9E3779B1u) >> (32 - m->tbits), s;
        uint32_t ck = (hc * 0x85EBCA6Bu) >> 25;
        m->idx[i] = j;
        m->chk[i] = ck;
        s = m->ht[j];
        if (PK_SLOT_CHECK(s) != ck) s = ck << 9; /* another context's slot: start over */
        m->ht[j] = s;
        x[i] = m->st[((s >> 16) ^ 0x8000) >> 4];
        /* newness: 256 for a context never seen, halving with each sighting */
        c = PK_SLOT_N(s);
        x[n + 2 + i] = 256 >> (c > 8 ? 8 : c);
        /* the last two bits seen in this context, +-256 and +-128 (0 while unknown): what
         * the slowly adapting p misses when a context changes its mind (-371 and -53 bytes) */
        x[2 * n + 2 + i] = c ? (s & 256 ? 256 : -256) : 0;
        x[3 * n + 2 + i] = c >= 2 ? (s & 128 ? 128 : -128) : 0;
    }
    /* match model */
    x[n] = 0;
    m->midx = 0xFFFF;
    if (m->mlen) {
        uint32_t eb = m->buf[m->mptr] | 256;
        if ((eb >> (8 - m->bits)) == m->c0) {
            uint32_t l = m->mlen > 31 ? 31 : m->mlen;
            m->mbit = eb >> (7 - m->bits) & 1;
            m->midx = l * 2 + m->mbit;
            x[n] = m->st[m->msm[m->midx] >> 4];
        } else
            m->mlen = 0;
    }
    x[n + 1] = 256;
    for (k = 0; k < nm; k++) {
        m->wset[k] = (k * PK_MIXSETS + pk_mixctx(m, m->cfg.mix[k])) * PK_NIN;
        m->dot[k] = pk_dot(x, m->w + m->wset[k], (uint32_t)m->nin);
        m->pm[k] = pk_squash(m->dot[k]);
    }
    k = m->dot[0];
    if (nm == 2) {
        /* a final mixer of the two and a bias, weights by the partial byte (issue 17: -48
         * bytes on the intro against their average) */
        m->dot[2] = 256;
        m->fset = m->c0 * 4;
        k = pk_dot(m->dot, m->fw + m->fset, 3);
    }
    p = pk_squash(k);
    m->fp = p;
    /* Final APMs: the mixed stretch k + 2048 (1..4095) picks knot j = k' >> 7 with weight
     * w = k' & 127 toward j + 1, in a row by the partial byte (order 0) and in one by the
     * partial byte and the low byte of the x86 parser's opcode; the output is 2/8 the
     * mixer's, 3/8 each APM's. Only the nearer knot learns. The coder needs 1..4095:
     * (2 p + 3 a + 3 a2 + 7) >> 3 with p in 1..4095 and a, a2 in 0..4095 stays there. */
    {
        uint32_t s = (uint32_t)(k + 2048), j = s >> 7, w = s & 127;
        uint32_t r2 = 256 + (m->c0 | (m->xop & 0xFF) << 8);
        const uint16_t* t = m->apm + m->c0 * 33 + j;
        const uint16_t* t2 = m->apm + r2 * 33 + j;
        int32_t a = (int32_t)(t[0] * (128 - w) + t[1] * w) >> 11;
        int32_t a2 = (int32_t)(t2[0] * (128 - w) + t2[1] * w) >> 11;
        m->aidx = m->c0 * 33 + j + (w >> 6);
        m->aidx2 = r2 * 33 + j + (w >> 6);
        p = (2 * p + 3 * a + 3 * a2 + 7) >> 3;
    }
    return p;
}

PK_API void pk_update(PkModel* m, int y)
{
    uint32_t i, n = m->cfg.n;
    int32_t k, nm = m->cfg.mix[1] == 0xFF ? 1 : 2;
    uint32_t lim = m->cfg.limit;
    /* counters: p moves by 1/(n + 1.5) toward the bit, n counts up to the limit */
    for (i = 0; i < n; i++) {
        uint32_t s = m->ht[m->idx[i]];
        uint32_t p = (s >> 16) ^ 0x8000, c = PK_SLOT_N(s);
        if (y)
            p += ((0xFFFF - p) * m->rt[c]) >> 16;
        else
            p -= (p * m->rt[c]) >> 16;
        if (c < lim) c++;
        m->ht[m->idx[i]] = (p ^ 0x8000) << 16 | m->chk[i] << 9 | (uint32_t)y << 8 | (s >> 1 & 128) | c;
    }
    {
        int32_t v = m->apm[m->aidx];
        m->apm[m->aidx] = (uint16_t)(v + ((((y << 16) - y) - v) >> 7));
        v = m->apm[m->aidx2];
        m->apm[m->aidx2] = (uint16_t)(v + ((((y << 16) - y) - v) >> 6));
    }
    if (m->midx != 0xFFFF) {
        int32_t v = m->msm[m->midx];
        m->msm[m->midx] = (uint16_t)(v + ((((y << 16) - v) >> 6)));
    }
    /* mixers */
    if (nm == 2) pk_train(m->dot, m->fw + m->fset, 3, ((y << 12) - m->fp) * 4);
    for (k = 0; k < nm; k++)
        pk_train(m->x, m->w + m->wset[k], (uint32_t)m->nin, ((y << 12) - m->pm[k]) * m->cfg.lr);
    /* bit / byte state */
    m->c0 = m->c0 << 1 | (uint32_t)y;
    if (++m->bits == 8) {
        uint8_t c = (uint8_t)m->c0;
        uint32_t mml = m->cfg.mml, pos;
        m->opb[m->okey] = c;
        m->buf[m->pos++] = c;
        pos = m->pos;
        pk_x86_parse(m, c);
        m->word = ((unsigned)((c | 32) - 'a') < 26u || (unsigned)(c - '0') < 10u || c == '_')
                      ? (m->word + c + 1) * 0x6F4F2A35u
                      : 0;
        m->c1 = c;
        m->c0 = 1;
        m->bits = 0;
        if (mml) {
            uint32_t h = 0;
            if (m->mlen && m->buf[m->mptr] == c) {
                m->mlen++;
                m->mptr++;
            } else
                m->mlen = 0;
            if (pos >= mml) {
                for (i = 1; i <= mml; i++) h = (h + m->buf[pos - i] + 1) * 0x6F4F2A35u;
                h >>= 32 - PK_MTBITS;
                if (!m->mlen) {
                    uint32_t p = m->mt[h];
                    if (p) {
                        uint32_t l = 0;
                        while (l < 32 && l < p && m->buf[p - 1 - l] == m->buf[pos - 1 - l]) l++;
                        if (l >= mml) {
                            m->mlen = l;
                            m->mptr = p;
                        }
                    }
                }
                m->mt[h] = pos;
            }
        }
        pk_byte_ctx(m);
    }
}

/* Stage-1 model, just enough to shrink the stage-2 stub: the average of an
 * order-1 and an order-0 bit counter (12 bit, rate 1/4).  Counters are stored
 * as p - 2048 so that zeroed memory means p = 1/2; the table has 65536 + 256
 * entries.  stage1.asm implements exactly this. */
#define PK_S1_ENTRIES (65536 + 256)
PK_API int pk_s1_p(const uint16_t* t, uint32_t ctx)
{
    return (uint16_t)(t[ctx] + t[65536 + (ctx & 255)] + 4096) >> 1;
}
static void pk_s1_count(uint16_t* c, int y)
{
    int p = (uint16_t)(*c + 2048);
    *c = (uint16_t)(*c + (y ? (4096 - p) >> 2 : -(p >> 2)));
}
PK_API void pk_s1_update(uint16_t* t, uint32_t ctx, int y)
{
    pk_s1_count(t + ctx, y);
    pk_s1_count(t + 65536 + (ctx & 255), y);
}

/* ------------------------------------------------------------------ coder */

typedef struct {
    uint32_t x1, x2, x;
    const uint8_t *in, *end;
} PkDec;

PK_API void pk_dec_init(PkDec* d, const uint8_t* in, uint32_t len)
{
    int i;
    d->x1 = 0;
    d->x2 = 0xFFFFFFFFu;
    d->x = 0;
    d->in = in;
    d->end = in + len;
    for (i = 0; i < 4; i++) d->x = d->x << 8 | (d->in < d->end ? *d->in++ : 0);
}

PK_API int pk_dec_bit(PkDec* d, int p)
{
    uint32_t xm = d->x1 + ((d->x2 - d->x1) >> 12) * (uint32_t)p;
    int y = d->x <= xm;
    if (y)
        d->x2 = xm;
    else
        d->x1 = xm + 1;
    while (((d->x1 ^ d->x2) & 0xFF000000u) == 0) {
        d->x1 <<= 8;
        d->x2 = d->x2 << 8 | 255;
        d->x = d->x << 8 | (d->in < d->end ? *d->in++ : 0);
    }
    return y;
}

/* decode n bytes into the model's history (m->buf + m->pos) */
PK_API void pk_decode(PkModel* m, PkDec* d, uint32_t n)
{
    uint32_t end = m->pos + n;
    while (m->pos < end) pk_update(m, pk_dec_bit(d, pk_predict(m)));
}

#ifndef PK_DECODER_ONLY
typedef struct {
    uint32_t x1, x2;
    uint8_t* out;
    uint32_t len, cap;
} PkEnc;

PK_API void pk_enc_init(PkEnc* e, uint8_t* out, uint32_t cap)
{
    e->x1 = 0;
    e->x2 = 0xFFFFFFFFu;
    e->out = out;
    e->len = 0;
    e->cap = cap;
}

PK_API void pk_enc_bit(PkEnc* e, int p, int y)
{
    uint32_t xm = e->x1 + ((e->x2 - e->x1) >> 12) * (uint32_t)p;
    if (y)
        e->x2 = xm;
    else
        e->x1 = xm + 1;
    while (((e->x1 ^ e->x2) & 0xFF000000u) == 0) {
        if (e->len < e->cap) e->out[e->len] = (uint8_t)(e->x2 >> 24);
        e->len++;
        e->x1 <<= 8;
        e->x2 = e->x2 << 8 | 255;
    }
}

/* Emit the fewest bytes that pin x inside [x1,x2] when the decoder pads with
 * zero bytes: a prefix v of x2 with v << k >= x1. */
PK_API void pk_enc_flush(PkEnc* e)
{
    int k;
    for (k = 1; k <= 4; k++) {
        uint32_t sh = 32 - 8 * k;
        uint32_t v = (e->x2 >> sh) << sh; /* x2 truncated to k bytes */
        if (v >= e->x1) {
            int j;
            for (j = 0; j < k; j++) {
                if (e->len < e->cap) e->out[e->len] = (uint8_t)(v >> (24 - 8 * j));
                e->len++;
            }
            return;
        }
    }
}
#endif

#ifdef __cplusplus
}
#endif
#endif
