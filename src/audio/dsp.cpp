#include "audio/dsp.h"
#include "audio/synth_params.h"
#include <math.h>
#include <string.h>

// exp2f and log2f only: MinGW's math.h turns expf and powf into the double versions, which the
// exe (no C runtime, src/platform/win32/crt.cpp) does not have.
static const float LOG2E = 1.44269504f;

int wave_harmonics(int level) { return int(WAVE_MAX_HARMONICS * exp2f(-0.25f * level)); }

int wave_level(float hz)
{
    // The smallest level with harmonics(level) * hz <= WAVE_TOP_HZ; harmonics() rounds down,
    // so the level from the continuous formula, rounded up, satisfies it.
    float x = 4.f * log2f(WAVE_MAX_HARMONICS * hz / WAVE_TOP_HZ);
    if (!(x > 0.f)) return 0;
    int level = int(x);
    if (float(level) < x) ++level;
    if (level >= WAVE_LEVELS) return WAVE_LEVELS - 1;
    // harmonics() rounds down: a richer level may still fit.
    while (level > 0 && wave_harmonics(level - 1) * hz <= WAVE_TOP_HZ) --level;
    return level;
}

void wave_tables_build(WaveTables& t)
{
    const int N = WAVE_TABLE_SIZE;
    for (int i = 0; i <= N; ++i) t.sine[i] = sinf(2.f * PI * float(i) / N);
    t.sine[N] = t.sine[0];
    // Add harmonics one at a time from the lowest and copy the sum out whenever it holds as many
    // as a level wants; sin(2 pi k i / N) is the sine table at (k i) mod N, exact and cheap.
    // Saw (falling from +1 to -1 at phase 0, the naive 1 - 2 phase): (2 / pi) sum sin(k x) / k.
    // Triangle (peak 1 at phase 1/4): (8 / pi^2) sum over odd k of (-1)^((k-1)/2) sin(k x) / k^2.
    float* saw = new float[2 * N];
    float* tri = saw + N;
    memset(saw, 0, sizeof(float) * 2 * N);
    int level = WAVE_LEVELS - 1;
    for (int k = 1; k <= WAVE_MAX_HARMONICS && level >= 0; ++k) {
        float a_saw = 2.f / (PI * k);
        float a_tri = k & 1 ? ((k >> 1) & 1 ? -1.f : 1.f) * 8.f / (PI * PI * k * k) : 0.f;
        for (int i = 0; i < N; ++i) {
            float s = t.sine[(k * i) & (N - 1)];
            saw[i] += a_saw * s;
            tri[i] += a_tri * s;
        }
        for (; level >= 0 && wave_harmonics(level) == k; --level) {
            memcpy(t.saw[level], saw, sizeof(float) * N);
            memcpy(t.tri[level], tri, sizeof(float) * N);
            t.saw[level][N] = saw[0];
            t.tri[level][N] = tri[0];
        }
    }
    delete[] saw;
}

float note_hz(float note) { return 440.f * exp2f((note - 69.f) * (1.f / 12.f)); }

unsigned phase_increment(float hz)
{
    if (hz > WAVE_TOP_HZ) hz = WAVE_TOP_HZ;
    if (!(hz > 0.f)) return 0;
    // Below 2^31 (hz < fs / 2), so the signed conversion is exact.
    return unsigned(int(hz * (4294967296.f / SAMPLE_RATE)));
}

float envelope_level(const Envelope& e, float t, float off)
{
    if (t < 0.f) return 0.f;
    float held = t < off ? t : off; // the envelope as if the note were still held
    float level;
    if (held < e.attack) {
        level = held / e.attack;
    } else if (e.decay > 0.f) {
        float x = (held - e.attack) / e.decay;
        level =
            e.sustain + (1.f - e.sustain) * (x > 20.f ? 0.f : exp2f(-ENVELOPE_LN100 * LOG2E * x));
    } else {
        level = e.sustain;
    }
    if (t <= off) return level;
    if (!(e.release > 0.f)) return 0.f;
    float x = (t - off) / e.release;
    return x > 20.f ? 0.f : level * exp2f(-ENVELOPE_LN100 * LOG2E * x);
}

void svf_coefficients(SvfCoefficients& c, int mode, float hz, float resonance)
{
    const float top = 0.45f * SAMPLE_RATE; // tan() grows without bound towards Nyquist
    if (hz > top) hz = top;
    if (hz < 10.f) hz = 10.f;
    if (resonance > 1.f) resonance = 1.f;
    if (resonance < 0.f) resonance = 0.f;
    c.g = tanf(PI * hz / SAMPLE_RATE);
    c.k = 1.41421356f * (1.f - 0.986f * resonance); // Q from 0.707 to about 50
    c.h = 1.f / (1.f + c.g * c.k + c.g * c.g);
    c.low = mode == FILTER_LP ? 1.f : 0.f;
    c.band = mode == FILTER_BP ? c.k : 0.f;
    c.high = mode == FILTER_HP ? 1.f : 0.f;
}

void delay_init(Delay& d, int length, float feedback, float damp)
{
    int size = 1;
    while (size <= length) size <<= 1;
    d.line = new float[size];
    memset(d.line, 0, sizeof(float) * size);
    d.mask = size - 1;
    d.length = length;
    d.pos = 0;
    d.feedback = feedback;
    d.damp = damp;
    d.state = 0;
}

void delay_free(Delay& d)
{
    delete[] d.line;
    d.line = 0;
}

void reverb_init(Reverb& r, int side, float rt60, float damp)
{
    // Primes, spread like Freeverb's (25 .. 37 ms combs, 5 .. 14 ms all-passes at 44.1 kHz); the
    // right side's are a little longer.
    static const short combs[2][REVERB_COMBS] = {{1109, 1187, 1277, 1361, 1423, 1493, 1559, 1621},
                                                 {1129, 1213, 1301, 1381, 1447, 1511, 1583, 1637}};
    static const short allpasses[2][REVERB_ALLPASSES] = {{557, 443, 347, 227},
                                                         {577, 461, 359, 241}};
    memset(&r, 0, sizeof r);
    if (rt60 < 0.05f) rt60 = 0.05f;
    for (int i = 0; i < REVERB_COMBS; ++i) {
        r.comb_length[i] = combs[side][i];
        r.comb_gain[i] = exp2f(-3.f * 3.32192809f * combs[side][i] / (SAMPLE_RATE * rt60));
    }
    for (int i = 0; i < REVERB_ALLPASSES; ++i) r.allpass_length[i] = allpasses[side][i];
    r.damp = damp;
    // Eight combs of power gain 1 / (1 - g^2) each: scaled so that the tail's power is about
    // that of the input.
    float g = r.comb_gain[0];
    r.input_gain = sqrtf((1.f - g * g) / REVERB_COMBS);
}

float reverb_process(Reverb& r, float x)
{
    x *= r.input_gain;
    const unsigned w = r.pos++;
    float sum = 0;
    for (int i = 0; i < REVERB_COMBS; ++i) {
        float* line = r.comb[i];
        float out = line[(w - r.comb_length[i]) & (REVERB_COMB_LINE - 1)];
        r.comb_state[i] = flush_denormal(out + (r.comb_state[i] - out) * r.damp);
        line[w & (REVERB_COMB_LINE - 1)] = x + r.comb_gain[i] * r.comb_state[i];
        sum += out;
    }
    // Schroeder all-pass: v[n] = x[n] + g v[n-M], y[n] = v[n-M] - g v[n], g = 0.5.
    for (int i = 0; i < REVERB_ALLPASSES; ++i) {
        float* line = r.allpass[i];
        float delayed = line[(w - r.allpass_length[i]) & (REVERB_ALLPASS_LINE - 1)];
        float v = sum + 0.5f * delayed;
        line[w & (REVERB_ALLPASS_LINE - 1)] = flush_denormal(v);
        sum = delayed - 0.5f * v;
    }
    return sum;
}

float finite_or_zero(float x)
{
    unsigned bits;
    memcpy(&bits, &x, 4);
    return (bits & 0x7f800000u) == 0x7f800000u ? 0.f : x; // NaN or infinity
}

void limit(float* x, float* gain, int n)
{
    const float attack = 1.f - exp2f(-1.44269504f / (LIMIT_ATTACK * SAMPLE_RATE));
    const float release = 1.f - exp2f(-1.44269504f / (LIMIT_RELEASE * SAMPLE_RATE));
    for (int i = 0; i < n; ++i) x[i] = finite_or_zero(x[i]);
    // The true peak between samples, as a BS.1770 meter finds it: four times oversampled by a
    // polyphase FIR, here a Hann-windowed sinc of 12 taps per phase (at 1/4, 2/4, 3/4 of the way
    // from sample i - 1 to i: taps i - 6 .. i + 5).
    const int TAPS = 12;
    float taps[3][TAPS];
    for (int p = 0; p < 3; ++p)
        for (int k = 0; k < TAPS; ++k) {
            float t = float(k - 6) + 0.25f * float(p + 1); // distance from the tap, samples
            float window = 0.5f + 0.5f * cosf(PI * t / 6.5f);
            taps[p][k] = t == 0.f ? 1.f : sinf(PI * t) / (PI * t) * window;
        }
    float g = 1.f, after = 0.f; // after: the peak between i and i + 1
    for (int i = n - 1; i >= 0; --i) {
        float a = x[i] < 0.f ? -x[i] : x[i];
        // Only near the ceiling can a point between samples pass it: band-limited signals
        // overshoot their samples by 3 dB at most (a full-scale tone at fs/4, sampled at 45°).
        float before = 0.f; // the peak between i - 1 and i
        float near = x[i > 0 ? i - 1 : 0];
        near = near < 0.f ? -near : near;
        if ((a > 0.7f * LIMIT_CEILING || near > 0.7f * LIMIT_CEILING) && i >= 6 && i + 5 < n) {
            for (int p = 0; p < 3; ++p) {
                float y = 0.f;
                for (int k = 0; k < TAPS; ++k) y += taps[p][k] * x[i - 6 + k];
                y = y < 0.f ? -y : y;
                before = before > y ? before : y;
            }
        }
        float peak = a > before ? a : before;
        peak = peak > after ? peak : after;
        after = before;
        float need = peak > LIMIT_CEILING ? LIMIT_CEILING / peak : 1.f;
        g += (1.f - g) * attack; // back in time, away from a peak, the gain recovers ...
        if (g > need) g = need;  // ... but never above what this sample needs
        gain[i] = g;
    }
    g = 1.f;
    for (int i = 0; i < n; ++i) {
        g += (1.f - g) * release;
        if (g > gain[i]) g = gain[i];
        x[i] *= g;
    }
}

short to_pcm16(float x)
{
    if (x > 1.f) x = 1.f;
    if (x < -1.f) x = -1.f;
    float s = x * 32767.f;
    return short(int(s + (s < 0.f ? -0.5f : 0.5f)));
}
