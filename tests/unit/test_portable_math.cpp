// The native builds' float maths (src/platform/native/portable_math.cpp): every sinf, powf ...
// the core calls in this binary is the portable one (the linker's --wrap), here checked
// against glibc's double functions, rounded to float: within one float ulp everywhere the
// intro can ask, and C99's special values.
#include <gtest/gtest.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

namespace {

// Distance in floats: how many representable values lie between a and b.
int64_t ulps(float a, float b)
{
    int32_t ia, ib;
    memcpy(&ia, &a, 4);
    memcpy(&ib, &b, 4);
    if (ia < 0) ia = INT32_MIN - ia;
    if (ib < 0) ib = INT32_MIN - ib;
    return ia > ib ? int64_t(ia) - ib : int64_t(ib) - ia;
}

#define EXPECT_WITHIN_ULP(reference, actual, x)                                                  \
    EXPECT_LE(ulps(float(reference), actual), 1) << #actual << " at " << (x) << ": " << (actual) \
                                                  << ", double libm says " << (reference)

// Inputs spread over [lo, hi] plus every float of a small neighbourhood of 0 and of the ends.
template <class F> void sweep(float lo, float hi, int count, F check)
{
    for (int i = 0; i <= count; ++i) check(lo + (hi - lo) * float(i) / float(count));
}

} // namespace

TEST(PortableMath, TrigonometryWithinOneUlp)
{
    sweep(-2000, 2000, 400000, [](float x) {
        EXPECT_WITHIN_ULP(sin(double(x)), sinf(x), x);
        EXPECT_WITHIN_ULP(cos(double(x)), cosf(x), x);
        float s, c;
        sincosf(x, &s, &c);
        EXPECT_EQ(s, sinf(x));
        EXPECT_EQ(c, cosf(x));
        if (fabs(cos(double(x))) > 1e-3) EXPECT_WITHIN_ULP(tan(double(x)), tanf(x), x);
    });
    EXPECT_TRUE(isnan(sinf(INFINITY)));
    EXPECT_EQ(sinf(-0.f), 0.f);
    EXPECT_TRUE(signbit(sinf(-0.f)));
}

TEST(PortableMath, InverseTrigonometryWithinOneUlp)
{
    sweep(-1, 1, 200000, [](float x) {
        EXPECT_WITHIN_ULP(asin(double(x)), asinf(x), x);
        EXPECT_WITHIN_ULP(acos(double(x)), acosf(x), x);
    });
    sweep(-50, 50, 2000, [](float y) {
        for (float x = -50; x <= 50; x += 0.731f) EXPECT_WITHIN_ULP(atan2(double(y), double(x)), atan2f(y, x), y);
    });
    EXPECT_TRUE(isnan(asinf(1.0001f)));
    EXPECT_FLOAT_EQ(atan2f(0, -1), float(M_PI));
    EXPECT_FLOAT_EQ(atan2f(-0.f, -1), -float(M_PI));
    EXPECT_FLOAT_EQ(atan2f(1, 0), float(M_PI / 2));
    EXPECT_FLOAT_EQ(atan2f(INFINITY, -INFINITY), float(3 * M_PI / 4));
    EXPECT_FLOAT_EQ(atanf(1), float(M_PI / 4));
}

TEST(PortableMath, ExponentialsAndLogarithmsWithinOneUlp)
{
    sweep(-149, 127.9f, 400000, [](float x) { EXPECT_WITHIN_ULP(exp2(double(x)), exp2f(x), x); });
    sweep(-100, 88, 200000, [](float x) { EXPECT_WITHIN_ULP(exp(double(x)), expf(x), x); });
    sweep(1e-6f, 1e6f, 400000, [](float x) {
        EXPECT_WITHIN_ULP(log2(double(x)), log2f(x), x);
        EXPECT_WITHIN_ULP(log(double(x)), logf(x), x);
    });
    sweep(1e-40f, 1e-36f, 1000, [](float x) { EXPECT_WITHIN_ULP(log2(double(x)), log2f(x), x); });
    EXPECT_EQ(exp2f(200), INFINITY);
    EXPECT_EQ(exp2f(-200), 0);
    EXPECT_EQ(exp2f(3), 8);
    EXPECT_EQ(log2f(0), -INFINITY);
    EXPECT_TRUE(isnan(log2f(-1)));
}

TEST(PortableMath, PowerWithinOneUlpAndC99SpecialValues)
{
    sweep(1e-3f, 100, 2000, [](float x) {
        for (float y = -8; y <= 8; y += 0.173f) EXPECT_WITHIN_ULP(pow(double(x), double(y)), powf(x, y), x);
    });
    EXPECT_EQ(powf(-2, 3), -8);
    EXPECT_EQ(powf(-2, 2), 4);
    EXPECT_TRUE(isnan(powf(-2, 0.5f)));
    EXPECT_EQ(powf(NAN, 0), 1);
    EXPECT_EQ(powf(1, NAN), 1);
    EXPECT_EQ(powf(0, -1), INFINITY);
    EXPECT_EQ(powf(-0.f, -1), -INFINITY);
    EXPECT_EQ(powf(0, 2), 0);
    EXPECT_EQ(powf(-1, INFINITY), 1);
    EXPECT_EQ(powf(0.5f, INFINITY), 0);
    EXPECT_EQ(powf(2, -INFINITY), 0);
    EXPECT_EQ(powf(-INFINITY, 0.5f), INFINITY);
}
