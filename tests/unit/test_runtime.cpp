// The runtime replacements the exe links instead of a C runtime, against the native build's
// float maths (src/platform/native/portable_math.cpp, itself checked against glibc's double
// functions in test_portable_math.cpp) and libc.
#include <gtest/gtest.h>
#include <math.h>
#include <string.h>
#include "runtime/rt_math.h"
#include "runtime/rt_memory.h"

namespace {

// Relative error with an absolute floor near zero, in units the tests state per function.
void expect_close(float expected, float actual, float tolerance, const char* what, float x)
{
    float scale = fabsf(expected) > 1 ? fabsf(expected) : 1;
    EXPECT_LE(fabsf(expected - actual) / scale, tolerance)
        << what << "(" << x << ") = " << actual << ", libm says " << expected;
}

} // namespace

TEST(RuntimeMath, Trigonometry)
{
    // x87 fsin/fcos are exact to a few ulp over the range the intro uses (|x| < 1e4).
    for (float x = -100; x <= 100; x += 0.0371f) {
        expect_close(sinf(x), rt_sin(x), 1e-6f, "sin", x);
        expect_close(cosf(x), rt_cos(x), 1e-6f, "cos", x);
        if (fabsf(cosf(x)) > 1e-3f) expect_close(tanf(x), rt_tan(x), 1e-5f, "tan", x);
    }
}

TEST(RuntimeMath, InverseTrigonometry)
{
    for (float x = -1; x <= 1; x += 0.001f) {
        expect_close(acosf(x), rt_acos(x), 1e-6f, "acos", x);
        expect_close(asinf(x), rt_asin(x), 1e-6f, "asin", x);
    }
    for (float y = -5; y <= 5; y += 0.37f)
        for (float x = -5; x <= 5; x += 0.41f)
            expect_close(atan2f(y, x), rt_atan2(y, x), 1e-6f, "atan2", y);
    EXPECT_FLOAT_EQ(rt_atan2(0, -1), atan2f(0, -1));
}

TEST(RuntimeMath, ExponentialsAndPowers)
{
    for (float x = -20; x <= 20; x += 0.013f) {
        expect_close(expf(x), rt_exp(x), 2e-6f, "exp", x);
        expect_close(exp2f(x), rt_exp2(x), 2e-6f, "exp2", x);
    }
    for (float x = 1e-6f; x < 1e6f; x *= 1.37f) {
        expect_close(logf(x), rt_log(x), 1e-6f, "log", x);
        expect_close(log2f(x), rt_log2(x), 1e-6f, "log2", x);
        expect_close(powf(x, 2.2f), rt_pow(x, 2.2f), 4e-6f, "pow(x,2.2)", x);
        expect_close(powf(x, 1 / 2.2f), rt_pow(x, 1 / 2.2f), 2e-6f, "pow(x,1/2.2)", x);
    }
    EXPECT_EQ(rt_pow(0, 0), 1.f);
    EXPECT_EQ(rt_pow(0, 3), 0.f);
    EXPECT_FLOAT_EQ(rt_pow(-2, 3), -8.f);
    EXPECT_FLOAT_EQ(rt_pow(-2, 2), 4.f);
}

TEST(RuntimeMath, RootsAndRounding)
{
    for (float x = 0; x < 1e4f; x += 0.77f) expect_close(sqrtf(x), rt_sqrt(x), 1e-7f, "sqrt", x);
    for (float x = -50; x <= 50; x += 0.25f) {
        EXPECT_EQ(floorf(x), rt_floor(x)) << x;
        EXPECT_EQ(ceilf(x), rt_ceil(x)) << x;
        EXPECT_EQ(fabsf(x), rt_fabs(x)) << x;
        EXPECT_FLOAT_EQ(fmodf(x, 3.3f), rt_fmod(x, 3.3f)) << x;
    }
    EXPECT_EQ(rt_floor(-0.5f), -1.f);
    EXPECT_EQ(rt_ceil(-0.5f), -0.f);
    // A huge quotient needs several fprem rounds.
    EXPECT_FLOAT_EQ(fmodf(1e30f, 7.f), rt_fmod(1e30f, 7.f));
}

TEST(RuntimeMemory, SetCopyMoveCompare)
{
    unsigned char a[300], b[300], expected[300];
    for (int i = 0; i < 300; ++i) a[i] = (unsigned char)(i * 7);
    EXPECT_EQ(rt_memset(b, 0xAB, 300), b);
    for (int i = 0; i < 300; ++i) ASSERT_EQ(b[i], 0xAB);
    EXPECT_EQ(rt_memcpy(b, a, 300), b);
    EXPECT_EQ(memcmp(a, b, 300), 0);
    EXPECT_EQ(rt_memcmp(a, b, 300), 0);
    b[150] ^= 1;
    EXPECT_NE(rt_memcmp(a, b, 300), 0);
    EXPECT_EQ(rt_memcmp(a, b, 150), 0);
    // Overlapping moves in both directions behave like memmove.
    memcpy(expected, a, 300);
    memmove(expected + 10, expected, 200);
    memcpy(b, a, 300);
    rt_memmove(b + 10, b, 200);
    EXPECT_EQ(memcmp(expected, b, 300), 0);
    memcpy(expected, a, 300);
    memmove(expected, expected + 10, 200);
    memcpy(b, a, 300);
    rt_memmove(b, b + 10, 200);
    EXPECT_EQ(memcmp(expected, b, 300), 0);
    EXPECT_EQ(rt_memset(b, 1, 0), b); // zero length touches nothing
}
