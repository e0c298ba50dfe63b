// The float maths of the native builds (the runner, intro-edit, the tests), the same on every
// x86-64 CPU. glibc picks its sinf, expf, powf ... at load time by the CPU's features (an FMA
// or an AVX2 path where the CPU has them), so the precalc's textures, meshes and animation
// could differ in the last bit from one machine to the next, and with them a golden frame.
// These take over the C names through the linker (--wrap, CMakeLists.txt: every native link
// of the core) and evaluate in double with IEEE-754's correctly rounded +, -, *, / and sqrt
// only, compiled without contraction (-ffp-contract=off): one result for one input on any
// machine, within an ulp of the true value after the rounding to float. The exe keeps its own
// x87 maths (src/runtime/rt_math.cpp): the Wine tests' tolerance covers the difference.
// Range reduction by three parts of pi/2 (Cody and Waite, "Software Manual for the Elementary
// Functions", 1980), series (Taylor, and atanh's for the logarithm) short enough on the
// reduced intervals to leave errors far below a float's ulp.
#include <math.h>
#include <stdint.h>
#include <string.h>

namespace {

// pi/2 in three parts: the first two hold 33 significant bits, so that n times them is exact
// for |n| < 2^20 (|x| < 1.6e6; beyond, the reduction loses bits but stays deterministic).
const double PIO2_1 = 0x1.921fb544p+0, PIO2_2 = 0x1.0b4611a6p-34, PIO2_3 = 2.0222662487959506e-21;
const double TWO_OVER_PI = 0.6366197723675814, PI = 3.141592653589793, PIO2 = 1.5707963267948966;
const double LN2 = 0.6931471805599453, LOG2E = 1.4426950408889634;

double nearest(double x) { return floor(x + 0.5); } // floor is exact on every libm

// sin and cos of r, |r| <= pi/4 (and a little): Taylor to r^13 / r^14, next terms < 3e-14.
double sin_poly(double r)
{
    double r2 = r * r;
    return r + r * r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
           r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0))))));
}

double cos_poly(double r)
{
    double r2 = r * r;
    return 1 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
           r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0)))))));
}

// x = n pi/2 + r; returns r, n mod 4 in *quadrant.
double reduce(double x, int* quadrant)
{
    double n = nearest(x * TWO_OVER_PI);
    *quadrant = int(n - 4 * floor(n * 0.25)); // n mod 4, exact for any n (no integer overflow)
    return ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
}

void sin_cos(double x, double* s, double* c)
{
    int q;
    double r = reduce(x, &q), sr = sin_poly(r), cr = cos_poly(r);
    double sins[4] = {sr, cr, -sr, -cr}, coss[4] = {cr, -sr, -cr, sr};
    *s = sins[q];
    *c = coss[q];
}

// atan(t), t >= 0: 1/t above 1, then two halvings of the angle, t / (1 + sqrt(1 + t^2)), bring
// t under tan(pi/16) ~ 0.2, where the series to t^23 leaves < 1e-18.
double atan_positive(double t)
{
    bool inverted = t > 1;
    if (inverted) t = 1 / t;
    t = t / (1 + sqrt(1 + t * t));
    t = t / (1 + sqrt(1 + t * t));
    double t2 = t * t, sum = 0;
    for (int k = 23; k >= 3; k -= 2) sum = t2 * ((k / 2 % 2 ? -1.0 : 1.0) / k + sum);
    double a = 4 * (t + t * sum);
    return inverted ? PIO2 - a : a;
}

double atan2_double(double y, double x)
{
    if (isnan(x) || isnan(y)) return x + y;
    double sign = signbit(y) ? -1 : 1;
    if (y == 0) return signbit(x) ? sign * PI : y; // (keeps the sign of a zero y)
    if (isinf(x) && isinf(y)) return sign * (x > 0 ? PI / 4 : 3 * PI / 4);
    if (isinf(x)) return x > 0 ? sign * 0.0 : sign * PI;
    if (x == 0 || isinf(y)) return sign * PIO2;
    double a = atan_positive(fabs(y / x));
    return sign * (x > 0 ? a : PI - a);
}

// 2^y for |y| in the float range: 2^n (by its bits) times e^(f ln 2), |f| <= 1/2, Taylor to
// the 14th power (< 1e-17).
double exp2_double(double y)
{
    if (isnan(y)) return y;
    if (y > 129) return INFINITY;
    if (y < -151) return 0;
    double n = nearest(y), g = (y - n) * LN2, sum = 1;
    for (int k = 14; k >= 1; --k) sum = 1 + g * sum / k;
    uint64_t bits = uint64_t(int64_t(n) + 1023) << 52;
    double scale;
    memcpy(&scale, &bits, sizeof scale);
    return sum * scale;
}

// log2 of a positive finite x: x = m 2^e, m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(s),
// s = (m - 1) / (m + 1), |s| < 0.172, the series to s^21 (< 1e-18).
double log2_double(double x)
{
    if (isnan(x) || x < 0) return NAN;
    if (x == 0) return -INFINITY;
    if (isinf(x)) return x;
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits); // a float's value is a normal double: no subnormal case
    int e = int((bits >> 52) & 0x7ff) - 1023;
    bits = (bits & ((uint64_t(1) << 52) - 1)) | (uint64_t(1023) << 52);
    double m;
    memcpy(&m, &bits, sizeof m);
    if (m > 1.4142135623730951) m *= 0.5, ++e;
    double s = (m - 1) / (m + 1), s2 = s * s, sum = 0;
    for (int k = 21; k >= 3; k -= 2) sum = s2 * (1.0 / k + sum);
    return e + 2 * (s + s * sum) * LOG2E;
}

bool is_integer(float y) { return floorf(y) == y; }
bool is_odd_integer(float y) { return is_integer(y) && fabsf(y) < 16777216.f && (int64_t(y) & 1); }

} // namespace

extern "C" {
float __wrap_sinf(float x)
{
    if (isinf(x)) return NAN;
    double s, c;
    sin_cos(x, &s, &c);
    return float(s);
}

float __wrap_cosf(float x)
{
    if (isinf(x)) return NAN;
    double s, c;
    sin_cos(x, &s, &c);
    return float(c);
}

void __wrap_sincosf(float x, float* s, float* c)
{
    if (isinf(x)) {
        *s = *c = NAN;
        return;
    }
    double sd, cd;
    sin_cos(x, &sd, &cd);
    *s = float(sd);
    *c = float(cd);
}

float __wrap_tanf(float x)
{
    if (isinf(x)) return NAN;
    double s, c;
    sin_cos(x, &s, &c);
    return float(s / c);
}

float __wrap_atan2f(float y, float x) { return float(atan2_double(y, x)); }
float __wrap_atanf(float x) { return float(atan2_double(x, 1)); }

float __wrap_asinf(float x)
{
    if (!(fabsf(x) <= 1)) return NAN;
    double d = x;
    return float(atan2_double(d, sqrt((1 - d) * (1 + d))));
}

float __wrap_acosf(float x)
{
    if (!(fabsf(x) <= 1)) return NAN;
    double d = x;
    return float(atan2_double(sqrt((1 - d) * (1 + d)), d));
}

float __wrap_exp2f(float x) { return float(exp2_double(x)); }
float __wrap_expf(float x) { return float(exp2_double(double(x) * LOG2E)); }
float __wrap_log2f(float x) { return float(log2_double(x)); }
float __wrap_logf(float x) { return float(log2_double(x) * LN2); }

// C99's special cases (F.9.4.4), then 2^(y log2 |x|).
float __wrap_powf(float x, float y)
{
    if (y == 0 || x == 1) return 1;
    if (isnan(x) || isnan(y)) return x + y;
    bool negative = false;
    if (x < 0 || (x == 0 && signbit(x))) {
        if (!isinf(y) && !is_integer(y) && x != 0 && !isinf(x)) return NAN;
        if (x == -1 && isinf(y)) return 1;
        negative = is_odd_integer(y);
        x = -x;
    }
    if (x == 0) return y < 0 ? (negative ? -INFINITY : INFINITY) : (negative ? -0.f : 0.f);
    float r = float(exp2_double(double(y) * log2_double(x)));
    return negative ? -r : r;
}
}
