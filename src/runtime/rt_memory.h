// memset/memcpy/memmove/memcmp without a C runtime. GCC emits calls to these names itself
// (struct copies, zero-initialisation), so the Win32 build exports them under the C names.
#pragma once
#include <stddef.h>

void* rt_memset(void* dst, int value, size_t n);
void* rt_memcpy(void* dst, const void* src, size_t n);
void* rt_memmove(void* dst, const void* src, size_t n);
int rt_memcmp(const void* a, const void* b, size_t n);
