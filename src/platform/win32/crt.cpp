// What the compiler and GLM expect from a C runtime, for an exe that links none (-nostdlib):
// the C names of the maths and memory functions, and operator new/delete on the process heap.
#include <windows.h>
#include "runtime/rt_math.h"
#include "runtime/rt_memory.h"

extern "C" {
// Called by GCC for struct copies and zeroing, and by the core through <string.h>.
void* memset(void* d, int v, size_t n) { return rt_memset(d, v, n); }
void* memcpy(void* d, const void* s, size_t n) { return rt_memcpy(d, s, n); }
void* memmove(void* d, const void* s, size_t n) { return rt_memmove(d, s, n); }
int memcmp(const void* a, const void* b, size_t n) { return rt_memcmp(a, b, n); }

// GLM and the core call the float versions; -ffast-math inlines some of them on x87, the
// rest land here.
float sinf(float x) { return rt_sin(x); }
float cosf(float x) { return rt_cos(x); }
float tanf(float x) { return rt_tan(x); }
float sqrtf(float x) { return rt_sqrt(x); }
float atan2f(float y, float x) { return rt_atan2(y, x); }
float acosf(float x) { return rt_acos(x); }
float asinf(float x) { return rt_asin(x); }
float expf(float x) { return rt_exp(x); }
float logf(float x) { return rt_log(x); }
float exp2f(float x) { return rt_exp2(x); }
float log2f(float x) { return rt_log2(x); }
float powf(float x, float y) { return rt_pow(x, y); }
float floorf(float x) { return rt_floor(x); }
float ceilf(float x) { return rt_ceil(x); }
float fmodf(float x, float y) { return rt_fmod(x, y); }
float fabsf(float x) { return rt_fabs(x); }
}

void* operator new(size_t n) { return HeapAlloc(GetProcessHeap(), 0, n); }
void* operator new[](size_t n) { return HeapAlloc(GetProcessHeap(), 0, n); }
void operator delete(void* p) { HeapFree(GetProcessHeap(), 0, p); }
void operator delete[](void* p) { HeapFree(GetProcessHeap(), 0, p); }
void operator delete(void* p, size_t) { HeapFree(GetProcessHeap(), 0, p); }
void operator delete[](void* p, size_t) { HeapFree(GetProcessHeap(), 0, p); }
