#include "runtime/rt_math.h"

// "t" = top of the x87 stack, "u" = the one below it. Values travel as long double so that
// GCC loads and pops them around each instruction itself.
typedef long double ld;

float rt_sin(float x)
{
    ld r;
    __asm__("fsin" : "=t"(r) : "0"((ld)x));
    return (float)r;
}

float rt_cos(float x)
{
    ld r;
    __asm__("fcos" : "=t"(r) : "0"((ld)x));
    return (float)r;
}

float rt_tan(float x)
{
    ld r;
    __asm__("fptan\n\tfstp %%st(0)" : "=t"(r) : "0"((ld)x)); // fptan pushes 1.0 after tan
    return (float)r;
}

float rt_sqrt(float x)
{
    ld r;
    __asm__("fsqrt" : "=t"(r) : "0"((ld)x));
    return (float)r;
}

float rt_atan2(float y, float x)
{
    ld r;
    __asm__("fpatan" : "=t"(r) : "0"((ld)x), "u"((ld)y) : "st(1)"); // atan(st1/st0)
    return (float)r;
}

float rt_asin(float x) { return rt_atan2(x, rt_sqrt((1 - x) * (1 + x))); }
float rt_acos(float x) { return rt_atan2(rt_sqrt((1 - x) * (1 + x)), x); }

float rt_exp2(float x)
{
    // 2^x = 2^int(x) * 2^frac(x); f2xm1 needs |frac| <= 1, fscale applies the integer part.
    ld r;
    // (AT&T operand order reverses fsub when the destination is not st(0): subtract into st(0).)
    __asm__("fld %%st(0)\n\t"
            "frndint\n\t"            // st0 = n, st1 = x
            "fxch\n\t"               // st0 = x, st1 = n
            "fsub %%st(1), %%st\n\t" // st0 = x - n, in [-0.5, 0.5]
            "f2xm1\n\t"
            "fld1\n\t"
            "faddp\n\t" // st0 = 2^(x-n), st1 = n
            "fscale\n\t"
            "fstp %%st(1)"
            : "=t"(r)
            : "0"((ld)x));
    return (float)r;
}

float rt_log2(float x)
{
    ld r;
    __asm__("fld1\n\tfxch\n\tfyl2x" : "=t"(r) : "0"((ld)x)); // 1 * log2(x)
    return (float)r;
}

float rt_exp(float x) { return rt_exp2(x * 1.44269504088896341f); }
float rt_log(float x) { return rt_log2(x) * 0.693147180559945309f; }

float rt_pow(float x, float y)
{
    if (x == 0) return y == 0 ? 1.f : 0.f;
    if (x < 0) {
        // Only integer exponents are meaningful for negative bases.
        float r = rt_exp2(y * rt_log2(-x));
        int n = (int)y;
        return (n & 1) ? -r : r;
    }
    return rt_exp2(y * rt_log2(x));
}

static float round_with(float x, unsigned short mode_bits)
{
    // Rounds with a temporary x87 control word: 0x0400 = down, 0x0800 = up, 0x0C00 = chop.
    unsigned short saved, changed;
    ld r;
    __asm__ volatile("fnstcw %0" : "=m"(saved));
    changed = (unsigned short)((saved & ~0x0C00) | mode_bits);
    __asm__ volatile("fldcw %0" ::"m"(changed));
    __asm__ volatile("frndint" : "=t"(r) : "0"((ld)x));
    __asm__ volatile("fldcw %0" ::"m"(saved));
    return (float)r;
}

float rt_floor(float x) { return round_with(x, 0x0400); }
float rt_ceil(float x) { return round_with(x, 0x0800); }

float rt_fmod(float x, float y)
{
    ld r;
    // fprem may stop after a partial reduction; repeat while C2 (bit 10 of the status) is set.
    __asm__("1:\n\t"
            "fprem\n\t"
            "fnstsw %%ax\n\t"
            "testb $4, %%ah\n\t"
            "jnz 1b"
            : "=t"(r)
            : "0"((ld)x), "u"((ld)y)
            : "ax", "cc");
    return (float)r;
}

float rt_fabs(float x) { return x < 0 ? -x : x; }
