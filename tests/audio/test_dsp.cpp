// The synth's parts against their definitions (issue 12, item 7): oscillator frequency,
// band-limiting, envelope times, filter cutoff, delay time, reverb decay, ducking depth; and
// the hygiene rules (no NaN/Inf out, denormals flushed, spans and thread counts agree).
#include "audio/render.h"
#include <gtest/gtest.h>
#include <math.h>
#include <algorithm>
#include <complex>
#include <string.h>
#include <vector>

namespace {

const double FS = SAMPLE_RATE;

const WaveTables& tables()
{
    static WaveTables* t = [] {
        WaveTables* w = new WaveTables;
        wave_tables_build(*w);
        return w;
    }();
    return *t;
}

// An instrument with everything off but one oscillator at full level, no envelope shape
// (instant attack, sustain 1), no filter, centred.
Instrument plain(int wave)
{
    Instrument i;
    for (float& p : i.p) p = 0;
    i.p[P_OSC1] = float(wave);
    i.p[P_OSC1_LEVEL] = 1;
    i.p[P_PW] = 0.5f;
    i.p[P_UNISON] = 1;
    i.p[P_SUSTAIN] = 1;
    i.p[P_CUTOFF] = 20000;
    i.p[P_LFO_RATE] = 1;
    i.p[P_RELEASE] = 0.01f;
    return i;
}

Note note_at(float pitch, int frames)
{
    Note n = {0, frames, pitch, pitch, 1.f};
    return n;
}

float hz_note(double hz) { return float(69 + 12 * log2(hz / 440)); }

std::vector<float> voice(const Instrument& instrument, float pitch, int frames, int extra = 0)
{
    std::vector<float> l(frames + extra), r(frames + extra);
    render_voice(tables(), instrument, note_at(pitch, frames), l.data(), r.data(), frames + extra);
    return l;
}

// Frequency from the rising zero crossings (linearly interpolated), skipping the first 10 ms.
double crossing_frequency(const std::vector<float>& x)
{
    double first = -1, last = -1;
    int count = 0;
    for (size_t i = 441; i + 1 < x.size(); ++i)
        if (x[i] < 0 && x[i + 1] >= 0) {
            double t = i + x[i] / (x[i] - x[i + 1]);
            if (first < 0) first = t;
            last = t;
            ++count;
        }
    return (count - 1) / ((last - first) / FS);
}

// |DFT|^2 of x (length a power of two), by a plain radix-2 FFT.
std::vector<double> power_spectrum(std::vector<double> re)
{
    size_t n = re.size();
    std::vector<std::complex<double>> a(re.begin(), re.end());
    for (size_t i = 1, j = 0; i < n; ++i) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (size_t len = 2; len <= n; len <<= 1) {
        std::complex<double> w = std::polar(1.0, -2 * M_PI / len);
        for (size_t i = 0; i < n; i += len) {
            std::complex<double> z = 1;
            for (size_t k = 0; k < len / 2; ++k, z *= w) {
                std::complex<double> u = a[i + k], v = a[i + k + len / 2] * z;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
            }
        }
    }
    std::vector<double> p(n / 2);
    for (size_t i = 0; i < n / 2; ++i) p[i] = std::norm(a[i]);
    return p;
}

// Energy away from the harmonics of f0 (what aliasing adds), relative to the harmonics', in dB.
// Blackman-Harris window: its side lobes (-92 dB) keep the harmonics out of the other bins.
double alias_db(const std::vector<double>& x, double f0)
{
    size_t n = x.size();
    std::vector<double> w(n);
    for (size_t i = 0; i < n; ++i) {
        double a = 2 * M_PI * i / (n - 1);
        w[i] = x[i] * (0.35875 - 0.48829 * cos(a) + 0.14128 * cos(2 * a) - 0.01168 * cos(3 * a));
    }
    std::vector<double> p = power_spectrum(w);
    double harmonic = 0, other = 0;
    for (size_t k = 1; k < p.size(); ++k) {
        double f = k * FS / n;
        double h = f / f0;
        bool near = fabs(h - floor(h + 0.5)) * f0 < 30 && h > 0.5;
        (near ? harmonic : other) += p[k];
    }
    return 10 * log10(other / harmonic);
}

} // namespace

// ---- oscillators --------------------------------------------------------------------------------

TEST(Oscillator, FrequencyWithinATenthOfAPercent)
{
    const int waves[] = {WAVE_SINE, WAVE_TRI, WAVE_SAW, WAVE_PULSE};
    const double freqs[] = {55, 110, 440, 1000, 3520};
    for (int wave : waves)
        for (double f : freqs) {
            std::vector<float> x = voice(plain(wave), hz_note(f), SAMPLE_RATE);
            double measured = crossing_frequency(x);
            EXPECT_NEAR(measured, f, f * 0.001) << "wave " << wave << " at " << f << " Hz";
        }
}

TEST(Oscillator, NoteToFrequency)
{
    EXPECT_FLOAT_EQ(note_hz(69), 440.f);
    EXPECT_NEAR(note_hz(60), 261.6256f, 0.001f);
    EXPECT_NEAR(note_hz(81), 880.f, 0.001f);
}

TEST(Oscillator, SawAt4kHzHasNoAliasingAbove60dB)
{
    // A 4 kHz saw: its first five harmonics lie below Nyquist, the rest would fold back.
    const double f0 = 4000;
    std::vector<float> x = voice(plain(WAVE_SAW), hz_note(f0), 1 << 15);
    std::vector<double> y(x.begin(), x.end());
    double ours = alias_db(y, f0);
    EXPECT_LT(ours, -60.0) << "alias energy relative to the harmonics";
    // The measure sees aliasing where there is some: a naive saw fails it badly.
    std::vector<double> naive(1 << 15);
    for (size_t i = 0; i < naive.size(); ++i) {
        double p = i * f0 / FS;
        naive[i] = 1 - 2 * (p - floor(p));
    }
    EXPECT_GT(alias_db(naive, f0), -30.0);
    // And so is the pulse (two band-limited saws) and the triangle.
    for (int wave : {WAVE_PULSE, WAVE_TRI}) {
        std::vector<float> z = voice(plain(wave), hz_note(f0), 1 << 15);
        EXPECT_LT(alias_db(std::vector<double>(z.begin(), z.end()), f0), -60.0) << "wave " << wave;
    }
}

TEST(Oscillator, TablesHoldOnlyHarmonicsBelowTheTop)
{
    for (float hz : {30.f, 100.f, 440.f, 2000.f, 4000.f, 9000.f, 15000.f}) {
        int level = wave_level(hz);
        EXPECT_LE(wave_harmonics(level) * hz, WAVE_TOP_HZ) << hz;
        // ... and the richest such table: the next richer one would pass the top.
        if (level > 0) {
            EXPECT_GT(wave_harmonics(level - 1) * hz, WAVE_TOP_HZ) << hz;
        }
    }
}

// ---- envelope --------------------------------------------------------------------------------

TEST(Envelope, ClosedFormMatchesItsDefinition)
{
    Envelope e = {0.1f, 0.2f, 0.5f, 0.3f};
    const float off = 1.f;
    EXPECT_FLOAT_EQ(envelope_level(e, 0.f, off), 0.f);
    EXPECT_FLOAT_EQ(envelope_level(e, 0.05f, off), 0.5f);                 // linear attack
    EXPECT_NEAR(envelope_level(e, 0.1f, off), 1.f, 1e-6);                 // peak at the attack time
    EXPECT_NEAR(envelope_level(e, 0.3f, off), 0.5f + 0.5f * 0.01f, 1e-5); // 99 % of the decay
    EXPECT_NEAR(envelope_level(e, 0.9f, off), 0.5f, 1e-6);                // sustain
    float at_off = envelope_level(e, off, off);
    EXPECT_NEAR(envelope_level(e, off + 0.3f, off), at_off * 0.01f, 1e-6); // release: 1 % left
    EXPECT_NEAR(envelope_level(e, off + 0.6f, off), at_off * 1e-4f, 1e-7); // -80 dB at 2x
    // A note shorter than the attack releases from where the attack got to.
    EXPECT_NEAR(envelope_level(e, 0.05f + 0.3f, 0.05f), 0.5f * 0.01f, 1e-6);
}

TEST(Envelope, RenderedVoiceFollowsIt)
{
    Instrument i = plain(WAVE_SINE);
    i.p[P_ATTACK] = 0.1f, i.p[P_DECAY] = 0.2f, i.p[P_SUSTAIN] = 0.5f, i.p[P_RELEASE] = 0.3f;
    int held = SAMPLE_RATE; // 1 s
    std::vector<float> x = voice(i, hz_note(1000), held, voice_tail(i));
    Envelope e = {0.1f, 0.2f, 0.5f, 0.3f};
    // The peak over one 1 kHz cycle around t against the closed form.
    for (float t : {0.05f, 0.1f, 0.3f, 0.6f, 1.1f, 1.3f}) {
        int at = int(t * SAMPLE_RATE);
        float peak = 0;
        for (int k = at - 22; k < at + 22; ++k) peak = fmaxf(peak, fabsf(x[k]));
        EXPECT_NEAR(peak, envelope_level(e, t, 1.f), 0.02f) << "t = " << t;
    }
    // The voice ends once released to -80 dB.
    EXPECT_EQ(voice_tail(i), int(2 * 0.3f * SAMPLE_RATE) + CONTROL_BLOCK);
}

// ---- filter ------------------------------------------------------------------------------------

namespace {
// Steady-state gain of the filter for a sine at f.
double svf_gain(int mode, float cutoff, float resonance, double f)
{
    SvfCoefficients c;
    svf_coefficients(c, mode, cutoff, resonance);
    Svf s = {0, 0};
    int n = int(FS * 0.5);
    double in = 0, out = 0;
    for (int i = 0; i < n; ++i) {
        float x = float(sin(2 * M_PI * f * i / FS));
        float y = svf_process(s, c, x);
        if (i >= n / 2) in += x * x, out += double(y) * y;
    }
    return sqrt(out / in);
}

double minus_3db_point(int mode, float cutoff)
{
    // Bisection on log frequency for gain = 1/sqrt(2); low-pass falls, high-pass rises.
    double lo = cutoff / 4.0, hi = cutoff * 4.0;
    if (hi > 0.45 * FS) hi = 0.45 * FS;
    for (int i = 0; i < 40; ++i) {
        double mid = sqrt(lo * hi);
        double g = svf_gain(mode, cutoff, 0, mid);
        bool above = mode == FILTER_LP ? g < M_SQRT1_2 : g > M_SQRT1_2;
        (above ? hi : lo) = mid;
    }
    return sqrt(lo * hi);
}
} // namespace

TEST(Filter, CutoffIsTheMinus3dBPoint)
{
    for (float fc : {100.f, 1000.f, 5000.f, 12000.f}) {
        EXPECT_NEAR(minus_3db_point(FILTER_LP, fc), fc, fc * 0.05) << "low-pass " << fc;
        EXPECT_NEAR(minus_3db_point(FILTER_HP, fc), fc, fc * 0.05) << "high-pass " << fc;
    }
}

TEST(Filter, BandPassPeaksAtUnityOnTheCutoffAndResonanceRaisesTheLowPassThere)
{
    EXPECT_NEAR(svf_gain(FILTER_BP, 1000, 0.5f, 1000), 1.0, 0.02);
    EXPECT_LT(svf_gain(FILTER_BP, 1000, 0.5f, 250), 0.5);
    EXPECT_NEAR(svf_gain(FILTER_LP, 1000, 0, 1000), M_SQRT1_2, 0.01);
    EXPECT_GT(svf_gain(FILTER_LP, 1000, 0.8f, 1000), 2.5); // Q about 3.4
    EXPECT_LT(svf_gain(FILTER_LP, 1000, 0, 8000), 0.02);   // -12 dB per octave
}

// ---- distortion and the master ---------------------------------------------------------------

TEST(Clip, SoftClipIsOddMonotonicAndBounded)
{
    float previous = -2;
    for (float x = -5; x <= 5; x += 0.01f) {
        float y = soft_clip(x);
        EXPECT_LE(fabsf(y), 1.f);
        EXPECT_GE(y, previous);
        EXPECT_FLOAT_EQ(y, -soft_clip(-x));
        previous = y;
    }
    EXPECT_NEAR(soft_clip(0.01f), 0.01f, 1e-5);
    EXPECT_FLOAT_EQ(soft_clip(3.f), 1.f);
}

TEST(Limiter, NoSamplePassesTheCeilingTheGainMovesSmoothlyAndQuietPartsPassUntouched)
{
    // A 0.3 sine with a burst at 2.5 for 20 ms in the middle, and a NaN and an infinity.
    int n = SAMPLE_RATE * 3;
    std::vector<float> x(n), y(n), gain(n);
    for (int i = 0; i < n; ++i) {
        x[i] = 0.3f * sinf(2 * PI * 440.f * i / SAMPLE_RATE);
        if (i >= SAMPLE_RATE && i < SAMPLE_RATE + 882) x[i] *= 2.5f / 0.3f;
    }
    x[100] = NAN;
    x[200] = INFINITY;
    y = x;
    limit(y.data(), gain.data(), n);
    EXPECT_EQ(y[100], 0.f);
    EXPECT_EQ(y[200], 0.f);
    float peak = 0, step = 0;
    for (int i = 0; i < n; ++i) {
        peak = fmaxf(peak, fabsf(y[i]));
        float g = i == 100 || i == 200 || x[i] == 0 ? 1.f : y[i] / x[i];
        float g0 = i < 2 || i - 1 == 100 || i - 1 == 200 || x[i - 1] == 0 ? g : y[i - 1] / x[i - 1];
        if (fabsf(x[i]) > 0.01f && fabsf(x[i - 1]) > 0.01f) step = fmaxf(step, fabsf(g - g0));
    }
    EXPECT_LE(peak, LIMIT_CEILING * 1.000001f);
    EXPECT_GT(peak, LIMIT_CEILING * 0.99f); // and it does not pull down more than it must
    EXPECT_LT(step, 0.03f) << "the largest gain change from one sample to the next";
    // 20 ms before the burst (13 attack times) and ten release times after it, nothing is
    // touched.
    for (int i = 300; i < SAMPLE_RATE - 882; ++i) ASSERT_NEAR(y[i], x[i], 1e-4f) << i;
    for (int i = SAMPLE_RATE + 882 + int(10 * LIMIT_RELEASE * SAMPLE_RATE); i < n; ++i)
        ASSERT_NEAR(y[i], x[i], 1e-4f) << i;
}

TEST(Limiter, SixteenBitConversionRoundsAndClamps)
{
    EXPECT_EQ(to_pcm16(2.f), 32767);
    EXPECT_EQ(to_pcm16(-2.f), -32767);
    EXPECT_EQ(to_pcm16(0.5f), 16384);
    EXPECT_EQ(to_pcm16(-0.5f), -16384);
    EXPECT_EQ(finite_or_zero(NAN), 0.f);
    EXPECT_EQ(finite_or_zero(-INFINITY), 0.f);
    EXPECT_EQ(finite_or_zero(0.25f), 0.25f);
}

// ---- send effects -----------------------------------------------------------------------------

TEST(Delay, EchoesAfterItsTempoSyncedTime)
{
    // A dotted eighth at the song's tempo.
    int length = int(0.75f * FRAMES_PER_BEAT + 0.5f);
    EXPECT_EQ(length, 16538);
    Delay d;
    delay_init(d, length, 0.5f, 0.f);
    std::vector<float> y(3 * length + 10);
    for (size_t i = 0; i < y.size(); ++i) y[i] = delay_process(d, i == 0 ? 1.f : 0.f);
    for (size_t i = 0; i < y.size(); ++i) {
        float want = i == size_t(length)       ? 1.f
                     : i == size_t(2 * length) ? 0.5f
                     : i == size_t(3 * length) ? 0.25f
                                               : 0.f;
        ASSERT_FLOAT_EQ(y[i], want) << "sample " << i;
    }
    delay_free(d);
}

TEST(Reverb, TailFallsSixtyDecibelsInItsRT60)
{
    for (float rt60 : {1.f, 2.6f}) {
        for (int side = 0; side < 2; ++side) {
            Reverb* r = new Reverb;
            reverb_init(*r, side, rt60, 0.f);
            int n = int(rt60 * 1.5f * SAMPLE_RATE);
            std::vector<double> e(n);
            for (int i = 0; i < n; ++i) {
                double y = reverb_process(*r, i == 0 ? 1.f : 0.f);
                e[i] = y * y;
            }
            // Schroeder's backward integration, the slope from -5 to -35 dB (a T30).
            std::vector<double> edc(n);
            double sum = 0;
            for (int i = n - 1; i >= 0; --i) edc[i] = sum += e[i];
            int t5 = -1, t35 = -1;
            for (int i = 0; i < n; ++i) {
                double db = 10 * log10(edc[i] / edc[0]);
                if (t5 < 0 && db <= -5) t5 = i;
                if (t35 < 0 && db <= -35) t35 = i;
            }
            ASSERT_GT(t35, t5);
            double measured = 2.0 * (t35 - t5) / FS; // 30 dB in that time: x2 for 60 dB
            EXPECT_NEAR(measured, rt60, rt60 * 0.1) << "side " << side;
            delete r;
        }
    }
}

TEST(Reverb, DampingShortensTheHighsAndSilenceGoesToExactZero)
{
    // Damping: after a second, the tail's high frequencies (its first difference) are far
    // weaker against the whole than without damping.
    double hf_ratio[2];
    for (int d = 0; d < 2; ++d) {
        Reverb* r = new Reverb;
        reverb_init(*r, 0, 2.f, d ? 0.5f : 0.f);
        double all = 0, high = 0;
        float previous = 0;
        for (int i = 0; i < SAMPLE_RATE * 3 / 2; ++i) {
            float y = reverb_process(*r, i == 0 ? 1.f : 0.f);
            if (i >= SAMPLE_RATE)
                all += double(y) * y, high += double(y - previous) * (y - previous);
            previous = y;
        }
        hf_ratio[d] = 10 * log10(high / all);
        delete r;
    }
    EXPECT_LT(hf_ratio[1], hf_ratio[0] - 10)
        << "undamped " << hf_ratio[0] << " dB, damped " << hf_ratio[1];

    Reverb* r = new Reverb;
    reverb_init(*r, 0, 2.f, 0.5f);
    for (int i = 0; i < 1000; ++i) reverb_process(*r, i % 7 == 0 ? 1.f : -0.3f);
    // 20 s of silence after an RT60 of 2 s is -600 dB: every state must be exactly 0 (no
    // denormals left circulating).
    for (int i = 0; i < 20 * SAMPLE_RATE; ++i) reverb_process(*r, 0.f);
    for (int c = 0; c < REVERB_COMBS; ++c) {
        EXPECT_EQ(r->comb_state[c], 0.f);
        for (int k = 0; k < REVERB_COMB_LINE; ++k) ASSERT_EQ(r->comb[c][k], 0.f);
    }
    for (int a = 0; a < REVERB_ALLPASSES; ++a)
        for (int k = 0; k < REVERB_ALLPASS_LINE; ++k) ASSERT_EQ(r->allpass[a][k], 0.f);
    delete r;
}

TEST(Filter, RingingDiesToExactZeroNotToDenormals)
{
    // A resonant low-pass rung by a burst of noise (1 % left after 10 ms), then nothing in: its
    // state decays through 1e-15 well within a second and is flushed; without the flush it
    // would crawl through the denormal range (down to 1e-45) for seconds, at a hundred times
    // the cost per sample on some CPUs.
    Instrument i = plain(WAVE_OFF);
    i.p[P_NOISE] = 1;
    i.p[P_NOISE_DECAY] = 0.01f;
    i.p[P_FILTER] = FILTER_LP;
    i.p[P_CUTOFF] = 200;
    i.p[P_RESONANCE] = 0.9f;
    std::vector<float> x = voice(i, 60, 3 * SAMPLE_RATE);
    float early = 0;
    for (int k = 0; k < SAMPLE_RATE / 10; ++k) early = fmaxf(early, fabsf(x[k]));
    EXPECT_GT(early, 0.01f);
    for (int k = 3 * SAMPLE_RATE / 2; k < 3 * SAMPLE_RATE; ++k)
        ASSERT_EQ(x[k], 0.f) << "sample " << k;
}

// ---- mixer: the sidechain ----------------------------------------------------------------------

namespace {
// A two-track song built by hand: track 0 triggers the ducking (its instrument is silent),
// track 1 holds a 200 Hz sine ducked by `depth`.
struct DuckSong {
    Song song;
    Track tracks[2];
    Instrument instruments[2];
    Note kicks[4];
    Note pad;
    DuckSong(float depth)
    {
        memset(&song, 0, sizeof song);
        instruments[0] = plain(WAVE_OFF);
        instruments[1] = plain(WAVE_SINE);
        instruments[1].p[P_DUCK] = depth;
        for (Instrument& i : instruments) i.p[P_VOLUME] = 0;
        for (int k = 0; k < 4; ++k) kicks[k] = {FRAMES_PER_BEAT * (k + 1), 100, 36, 36, 1};
        pad = {0, 6 * FRAMES_PER_BEAT, hz_note(200), hz_note(200), 0.5f};
        memset(tracks, 0, sizeof tracks);
        tracks[0] = {0, 4, kicks, {}};
        tracks[1] = {1, 1, &pad, {}};
        song.p[P_MASTER] = 0;
        song.p[P_DELAY_LEFT] = song.p[P_DELAY_RIGHT] = 0.5f;
        song.p[P_REVERB_TIME] = 1;
        song.p[P_DUCK_SOURCE] = 0;
        song.p[P_DUCK_ATTACK] = 0.005f;
        song.p[P_DUCK_RELEASE] = 0.2f;
        song.bars = 2;
        song.frames = 8 * FRAMES_PER_BEAT;
        song.track_count = 2;
        song.instrument_count = 2;
        song.tracks = tracks;
        song.instruments = instruments;
        song.duck_blocks = song.frames / CONTROL_BLOCK + 1;
        song.duck = new float[song.duck_blocks];
        for (int b = 0; b < song.duck_blocks; ++b) {
            int frame = b * CONTROL_BLOCK, since = -1;
            for (const Note& k : kicks)
                if (k.start <= frame) since = frame - k.start;
            float t = since / FS;
            float u = (t - 0.005f) / 0.2f;
            song.duck[b] = since < 0    ? 0.f
                           : t < 0.005f ? t / 0.005f
                           : u < 1      ? (1 - u) * (1 - u)
                                        : 0.f;
        }
    }
    ~DuckSong() { delete[] song.duck; }
    std::vector<short> render(int parts, int first = 0, int end = -1)
    {
        if (end < 0) end = song.frames;
        std::vector<short> out(2 * (end - first));
        RenderJob job;
        render_begin(job, song, tables(), first, end, parts, out.data());
        render_run(job);
        render_end(job);
        return out;
    }
};

double rms_around(const std::vector<short>& pcm, int frame, int half)
{
    double sum = 0;
    for (int i = frame - half; i < frame + half; ++i) sum += double(pcm[2 * i]) * pcm[2 * i];
    return sqrt(sum / (2 * half));
}
} // namespace

TEST(Mixer, KickDucksToItsDepth)
{
    DuckSong s(0.6f);
    std::vector<short> pcm = s.render(2);
    int kick = 2 * FRAMES_PER_BEAT;
    double ducked = rms_around(pcm, kick + int(0.005 * FS) + 110, 110); // 5 ms: fully ducked
    double free = rms_around(pcm, kick - int(0.1 * FS), 441);           // before the kick
    double recovered = rms_around(pcm, kick + int(0.3 * FS), 441);      // after the release
    EXPECT_NEAR(20 * log10(ducked / free), 20 * log10(1 - 0.6), 0.5);
    EXPECT_NEAR(recovered / free, 1.0, 0.02);
    DuckSong none(0.f);
    std::vector<short> plain_pcm = none.render(1);
    EXPECT_NEAR(rms_around(plain_pcm, kick + int(0.005 * FS) + 110, 110) / free, 1.0, 0.02);
}

TEST(Render, ThreadCountDoesNotChangeASample)
{
    DuckSong s(0.6f);
    std::vector<short> one = s.render(1), three = s.render(3), eight = s.render(8);
    EXPECT_EQ(one, three);
    EXPECT_EQ(one, eight);
}

TEST(Render, SpanMatchesTheWholeRender)
{
    DuckSong s(0.6f);
    std::vector<short> whole = s.render(2);
    int first = 3 * FRAMES_PER_BEAT + 1234, end = 5 * FRAMES_PER_BEAT;
    std::vector<short> span = s.render(2, first, end);
    ASSERT_EQ(span.size(), size_t(2 * (end - first)));
    int worst = 0;
    for (size_t i = 0; i < span.size(); ++i)
        worst = std::max(worst, abs(span[i] - whole[2 * first + i]));
    EXPECT_LE(worst, 1); // the effects start from the pre-roll: within an LSB
}
