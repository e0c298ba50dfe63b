// The synth's building blocks, each small enough to test against its definition
// (tests/audio/test_dsp.cpp): band-limited wavetable oscillators, the analytic ADSR envelope,
// the state-variable filter, soft clipping, noise, and the send effects (delay, reverb) with the
// master's DC blocker. Platform free: no OS header, no STL; the exe runs it on x87, the runner
// on SSE, so nothing here depends on the last bit of a float (phases are integers, envelope
// stages are decided by sample counts).
#pragma once

const int SAMPLE_RATE = 44100;
// Envelopes, pitch and filter coefficients are recomputed every CONTROL_BLOCK samples and
// interpolated (gains) or held (coefficients) in between: 0.73 ms.
const int CONTROL_BLOCK = 32;
const float PI = 3.14159265f;
// The per-sample helpers must inline into the voice loop: -Os would call them, and on x87 a call
// spills every value on the FPU stack (about twice the render time under Wine).
#define DSP_INLINE inline __attribute__((always_inline))

// Denormal floats make feedback loops that decay into silence very slow, and x87 has no
// flush-to-zero mode: feedback state goes through this once per block or sample. (Written as
// a comparison: -ffast-math would fold the usual "add and subtract a tiny offset".)
DSP_INLINE float flush_denormal(float x) { return x > -1e-15f && x < 1e-15f ? 0.f : x; }

// White noise: a 32-bit linear congruential generator (the constants of Numerical Recipes),
// integer arithmetic, so the exe and the runner draw the same numbers. Uniform in [-1, 1).
struct Noise {
    unsigned state;
    DSP_INLINE float next()
    {
        state = state * 1664525u + 1013904223u;
        return float(int(state)) * (1.f / 2147483648.f);
    }
};

// ---- band-limited oscillators --------------------------------------------------------------
// Mip-mapped wavetables (additive synthesis, as in a table-lookup oscillator of F. R. Moore's
// "Elements of Computer Music"): one single-cycle table per quarter octave, holding exactly the
// harmonics that stay below WAVE_TOP_HZ at the highest pitch it plays. No harmonic above
// Nyquist is ever produced, so nothing folds back (issue 12 asks for no audible aliasing at high
// notes: a 4 kHz saw is its first four harmonics). A pulse of width w is the difference of two
// saws w apart in phase (so PWM costs nothing extra); a square is a pulse of width 0.5.
// Phases are 32-bit integers (a full cycle = 2^32): wrap-around is free and exact.
const int WAVE_TABLE_BITS = 11;
const int WAVE_TABLE_SIZE = 1 << WAVE_TABLE_BITS;
const int WAVE_MAX_HARMONICS = 512; // the lowest table (notes below 41 Hz lose nothing audible)
const int WAVE_LEVELS = 37;         // harmonics floor(512 * 2^(-level / 4)): 512 .. 1
const float WAVE_TOP_HZ = 20947.f;  // 0.95 of Nyquist: margin for vibrato within a block

struct WaveTables {
    // +1: the first sample repeated, so interpolation never wraps.
    float sine[WAVE_TABLE_SIZE + 1];
    float tri[WAVE_LEVELS][WAVE_TABLE_SIZE + 1];
    float saw[WAVE_LEVELS][WAVE_TABLE_SIZE + 1];
};
void wave_tables_build(WaveTables& tables);
int wave_harmonics(int level);
// The level whose every harmonic at `hz` lies below WAVE_TOP_HZ (the richest such table).
int wave_level(float hz);
// Table lookup, linear interpolation between entries.
DSP_INLINE float wave_read(const float* table, unsigned phase)
{
    unsigned i = phase >> (32 - WAVE_TABLE_BITS);
    float f = float(int(phase & ((1u << (32 - WAVE_TABLE_BITS)) - 1))) *
              (1.f / float(1u << (32 - WAVE_TABLE_BITS)));
    return table[i] + (table[i + 1] - table[i]) * f;
}
// The phase increment per sample of a frequency (clamped to WAVE_TOP_HZ).
unsigned phase_increment(float hz);
float note_hz(float note); // MIDI note (69 = A 440 Hz, fractions allowed) to Hz

// ---- envelope ---------------------------------------------------------------------------------
// ADSR with times in seconds: a linear attack from 0 to 1 over `attack`; an exponential decay
// towards `sustain` that has covered 99 % of the way after `decay`; `sustain` until the note
// ends at `off`; an exponential release that is down to 1 % of its start after `release`
// (so -80 dB after twice that: where a voice stops). Evaluated in closed form at any time,
// which is what lets any span of the song render on its own (render.cpp).
struct Envelope {
    float attack, decay, sustain, release;
};
const float ENVELOPE_LN100 = 4.6051702f; // ln(100): "1 % left"
float envelope_level(const Envelope& e, float time, float off);

// ---- state-variable filter ------------------------------------------------------------------
// The trapezoidal-integration (zero-delay feedback, "topology-preserving") state-variable
// filter of V. Zavalishin, "The Art of VA Filter Design" (2012), ch. 4: two integrators with
// the bilinear transform's prewarped gain g = tan(pi fc / fs), so the analog response is
// reproduced exactly at fc; damping k = 1/Q. resonance 0 is Q = 1/sqrt(2) (Butterworth: the
// low-pass is -3 dB at fc); towards 1, Q grows to 50. The band-pass is scaled by k (unity gain at
// its peak).
struct SvfCoefficients {
    float g, k, h;         // h = 1 / (1 + g k + g^2)
    float low, band, high; // output mix of the mode
};
struct Svf {
    float s1, s2;
};
void svf_coefficients(SvfCoefficients& c, int mode, float hz, float resonance);
DSP_INLINE float svf_process(Svf& s, const SvfCoefficients& c, float x)
{
    float high = (x - (c.k + c.g) * s.s1 - s.s2) * c.h;
    float v = c.g * high;
    float band = v + s.s1;
    s.s1 = band + v;
    float w = c.g * band;
    float low = w + s.s2;
    s.s2 = low + w;
    return c.low * low + c.band * band + c.high * high;
}

// ---- distortion --------------------------------------------------------------------------------
// tanh's [3/2] Pade approximant x (27 + x^2) / (27 + 9 x^2), which reaches 1 with zero slope at
// |x| = 3, and 1 beyond: odd, monotonic, smooth, x for small x.
DSP_INLINE float soft_clip(float x)
{
    if (x > 3.f) return 1.f;
    if (x < -3.f) return -1.f;
    float x2 = x * x;
    float y = x * (27.f + x2) / (27.f + 9.f * x2);
    return y > 1.f ? 1.f : y < -1.f ? -1.f : y; // rounding near |x| = 3 must not pass 1
}

// ---- send effects and the master (one stereo side each: the two sides run on two threads) ----
// A delay line with feedback through a one-pole low-pass (the echoes darken as they repeat).
struct Delay {
    float* line;
    int mask, length, pos;
    float feedback, damp, state;
};
void delay_init(Delay& d, int length, float feedback, float damp); // length in samples
void delay_free(Delay& d);
DSP_INLINE float delay_process(Delay& d, float x)
{
    float out = d.line[(d.pos - d.length) & d.mask];
    d.state = flush_denormal(out + (d.state - out) * d.damp);
    d.line[d.pos & d.mask] = x + d.state * d.feedback;
    ++d.pos;
    return out;
}

// The reverb has Freeverb's structure (Jezar at Dreampoint, 2000, after M. R. Schroeder's
// "Natural sounding artificial reverberation", 1962, and J. A. Moorer's low-pass comb, 1979):
// eight parallel feedback combs, each with a one-pole low-pass in its loop, into four Schroeder
// all-passes in series; the two sides use different lengths so they decorrelate. The comb
// lengths here are our own primes; each comb's feedback is set from the wanted RT60 (the time
// the tail takes to fall 60 dB) as g = 10^(-3 L / (fs RT60)), so all eight decay alike.
const int REVERB_COMBS = 8, REVERB_ALLPASSES = 4;
// Lines are powers of two, read `length` behind one shared write position: no wrap per line.
const int REVERB_COMB_LINE = 2048, REVERB_ALLPASS_LINE = 1024;
struct Reverb {
    float comb[REVERB_COMBS][REVERB_COMB_LINE];
    float allpass[REVERB_ALLPASSES][REVERB_ALLPASS_LINE];
    int comb_length[REVERB_COMBS], allpass_length[REVERB_ALLPASSES];
    float comb_gain[REVERB_COMBS], comb_state[REVERB_COMBS];
    unsigned pos;
    float damp, input_gain;
};
void reverb_init(Reverb& r, int side, float rt60, float damp);
float reverb_process(Reverb& r, float x);

// One-pole DC blocker (a high-pass at 5 Hz): y = x - x1 + R y1.
struct DcBlocker {
    float x1, y1;
};
DSP_INLINE float dc_block(DcBlocker& d, float x)
{
    const float R = 1.f - 2.f * PI * 5.f / SAMPLE_RATE;
    float y = x - d.x1 + R * d.y1;
    d.x1 = x;
    d.y1 = flush_denormal(y);
    return y;
}

// The master's limiter, on a whole side at once (the song renders offline, so it can look
// ahead for free): the gain needed at each sample, min(1, LIMIT_CEILING / |x|), is smoothed
// backwards in time (an attack of LIMIT_ATTACK seconds that starts before the peak) and then
// forwards (a release of LIMIT_RELEASE), never rising above what a sample needs. So no sample
// passes the ceiling and the gain moves smoothly: no clipped corners, whose overshoot between
// samples would push the true peak over -0.5 dBFS. `gain` is scratch of n floats. Values that are
// not finite (which no part should make; the bit test is cheap) become silence first.
const float LIMIT_CEILING = 0.871f; // -1.2 dBFS: the margin for what 12 taps do not see
const float LIMIT_ATTACK = 0.0015f, LIMIT_RELEASE = 0.08f;
void limit(float* x, float* gain, int n);
float finite_or_zero(float x);
short to_pcm16(float x); // [-1, 1] to 16 bits, rounded
