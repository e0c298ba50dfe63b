#include "runtime/rt_memory.h"

// rep stosb / rep movsb: 2 bytes of code each, and GCC cannot turn them back into calls to
// memset/memcpy (which would recurse into themselves).
void* rt_memset(void* dst, int value, size_t n)
{
    void* d = dst;
    __asm__ volatile("rep stosb" : "+D"(d), "+c"(n) : "a"(value) : "memory");
    return dst;
}

void* rt_memcpy(void* dst, const void* src, size_t n)
{
    void* d = dst;
    __asm__ volatile("rep movsb" : "+D"(d), "+S"(src), "+c"(n) : : "memory");
    return dst;
}

void* rt_memmove(void* dst, const void* src, size_t n)
{
    if ((const char*)dst <= (const char*)src || (const char*)dst >= (const char*)src + n)
        return rt_memcpy(dst, src, n);
    // Overlapping with dst above src: copy backwards with the direction flag set.
    void* d = (char*)dst + n - 1;
    const void* s = (const char*)src + n - 1;
    __asm__ volatile("std\n\trep movsb\n\tcld" : "+D"(d), "+S"(s), "+c"(n) : : "memory");
    return dst;
}

int rt_memcmp(const void* a, const void* b, size_t n)
{
    const unsigned char *p = (const unsigned char*)a, *q = (const unsigned char*)b;
    for (; n; --n, ++p, ++q)
        if (*p != *q) return *p - *q;
    return 0;
}
