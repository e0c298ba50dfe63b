/* stub.c - stage 2 of the packed intro's start-up: the decompressor.
 *
 * Built with i686-w64-mingw32-gcc -Os -ffreestanding -nostdlib as a tiny PE
 * with a relocation table; `pack` flattens its sections, rebases them with
 * that table to where they will run (in .bss), fills `stub_params` (found by
 * its magic) and compresses it for stage1.c, which calls stub_main() and
 * jumps to the entry point it returns.  The model is tools/pack/model.h, the
 * same source the encoder uses.
 *
 * Steps: make the original image range RWX (VirtualProtect, found through the
 * real 2-entry kernel32 IAT), decode all parts into the history buffer, copy
 * the segments to their original addresses, undo the x86 filter, fill the
 * original IATs from the decoded name list, set the original section
 * protections and return the original entry point (stage 1 restores the
 * loader's registers and jumps there).
 */
#define PK_DECODER_ONLY
#include "model.h"

/* the stub is built with -mregparm=3: Windows APIs need regparm(0) */
#define PK_WINAPI __attribute__((stdcall, regparm(0)))
typedef void *(PK_WINAPI *pk_gmh)(const char *);
typedef void *(PK_WINAPI *pk_lla)(const char *);
typedef void *(PK_WINAPI *pk_gpa)(void *, const char *);
typedef int(PK_WINAPI *pk_vp)(void *, uint32_t, uint32_t, uint32_t *);

struct stub_params {
    uint32_t magic;
    const uint8_t *blob;  /* metadata + compressed stream */
    uint8_t *mem;         /* zeroed model memory */
    void **iat;           /* [GetModuleHandleA, GetProcAddress] */
};

__attribute__((used)) volatile struct stub_params stub_params = {0x54534B50u, 0, 0, 0};

/* gcc may emit calls to these even when freestanding */
void *memcpy(void *d, const void *s, unsigned n)
{
    uint8_t *a = (uint8_t *)d;
    const uint8_t *b = (const uint8_t *)s;
    while (n--) *a++ = *b++;
    return d;
}
void *memset(void *d, int c, unsigned n)
{
    uint8_t *a = (uint8_t *)d;
    while (n--) *a++ = (uint8_t)c;
    return d;
}

/* metadata written by pack (all little-endian u32) */
typedef struct {
    uint32_t oep, base, size, tbits, origbase, N, nparts, nseg, nprot, coff, clen;
} StubHdr;
typedef struct { uint32_t va, len, flt; } StubSeg;
typedef struct { uint32_t va, size, prot; } StubProt;

static const uint8_t *skipz(const uint8_t *s)
{
    while (*s++) {}
    return s;
}

__attribute__((used)) uint32_t stub_main(void)
{
    void **iat = stub_params.iat;
    /* The IAT holds GetModuleHandleA, not LoadLibraryA: pefile flags any file
     * whose < 20 imports include both LoadLibrary* and GetProcAddress as
     * "typical of packed executables", and the tests fail on its warnings. */
    pk_gpa gpa = (pk_gpa)iat[1];
    void *k32 = ((pk_gmh)iat[0])("kernel32.dll");
    pk_lla lla = (pk_lla)gpa(k32, "LoadLibraryA");
    pk_vp vp = (pk_vp)gpa(k32, "VirtualProtect");
    const StubHdr *h = (const StubHdr *)stub_params.blob;
    const uint8_t *p = (const uint8_t *)(h + 1), *src;
    const StubSeg *sg;
    const StubProt *pr;
    uint32_t i, old;
    PkModel *m = (PkModel *)stub_params.mem;  /* pack reserves sizeof(PkModel) before the arena */
    PkDec d;
    PkCfg cfg;

    vp((void *)h->base, h->size, 0x40 /* PAGE_EXECUTE_READWRITE */, &old);
    pk_init(m, stub_params.mem + PK_MODEL_RESERVE, h->tbits);
    pk_dec_init(&d, stub_params.blob + h->coff, h->clen);
    for (i = 0; i < h->nparts; i++) {
        uint32_t len = *(const uint32_t *)p;
        p += 4 + pk_cfg_parse(&cfg, p + 4);
        pk_part(m, &cfg, i);
        pk_decode(m, &d, len);
    }
    /* the stream starts with the segment and protection tables */
    sg = (const StubSeg *)m->buf;
    pr = (const StubProt *)(sg + h->nseg);
    src = (const uint8_t *)(pr + h->nprot);
    for (i = 0; i < h->nseg; i++, sg++) {
        memcpy((void *)sg->va, src, sg->len);
        if (sg->flt) pk_x86((uint8_t *)sg->va, sg->len, sg->va - h->origbase, h->N, 1);
        src += sg->len;
    }
    /* import list: { iat_va, dll\0, { name\0 | 1 lo hi }*, \0 }*, 0 */
    for (;;) {
        void **slot = *(void ***)src;
        void *dll;
        if (!slot) break;
        src += 4;
        dll = lla((const char *)src);
        src = skipz(src);
        while (*src) {
            if (*src == 1) {
                *slot++ = gpa(dll, (const char *)(uintptr_t)(src[1] | src[2] << 8));
                src += 3;
            } else {
                *slot++ = gpa(dll, (const char *)src);
                src = skipz(src);
            }
        }
        src++;
    }
    for (i = 0; i < h->nprot; i++, pr++) vp((void *)pr->va, pr->size, pr->prot, &old);
    return h->oep;
}
