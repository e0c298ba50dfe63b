#include "audio/render.h"
#include "audio/workers.h"
#include <math.h>
#include <string.h>

namespace {

const int MAX_UNISON = 8;
const float LN100_LOG2E = ENVELOPE_LN100 * 1.44269504f; // exp(-ln100 x) = 2^(-this x)

float db_gain(float db) { return exp2f(db * (3.32192809f / 20.f)); } // 10^(dB / 20)

// Where a voice's samples go: the buses of a render (frames [from, to) of them), or, for
// render_voice, just a left and a right buffer without the channel strip.
struct Strip {
    float* bus[BUS_COUNT]; // bus[b][frame - base]; the sends may be null
    int base, from, to;
    const Song* song;   // null: no channel strip
    const Track* track; // its curves
    float volume;       // its instrument's volume as a gain
};

const float* wave_table(const WaveTables& t, int wave, float hz)
{
    if (wave == WAVE_SINE) return t.sine;
    int level = wave_level(hz);
    return wave == WAVE_TRI ? t.tri[level] : t.saw[level];
}

// The channel strip's gain at `frame`: volume with its curve, ducked by the sidechain.
float strip_gain(const Strip& strip, const float* p, int frame)
{
    if (!strip.song) return 1.f;
    const Curve& volume = strip.track->curves[CURVE_VOLUME];
    float gain = strip.volume; // db_gain(p[P_VOLUME]), when there is no curve
    if (volume.count) gain = db_gain(p[P_VOLUME] + curve_value(volume, frame));
    return gain * (1.f - p[P_DUCK] * duck_level(*strip.song, frame));
}

// The amplitude restarts BURSTS times, BURST_TIME apart, each falling as (1 - x)^2; then the
// envelope goes on alone (a hand clap's flutter, then its tail).
float burst_gain(const float* p, float t)
{
    float n = p[P_BURSTS], every = p[P_BURST_TIME];
    if (!(n > 0.f) || !(every > 0.f) || t >= n * every) return 1.f;
    float x = t / every;
    x -= floorf(x);
    return (1.f - x) * (1.f - x);
}

// One note, from its note-on, through the voice: oscillators (unison), noise, filter,
// distortion, amplitude; then the channel strip into the buses. Everything that changes over
// time is worked out per CONTROL_BLOCK; samples before strip.from are made (the voice's state
// needs them) but not written.
void render_note(const WaveTables& tables, const Instrument& instrument, const Note& note,
                 unsigned seed, const Strip& strip)
{
    const float* p = instrument.p;
    const float inv_fs = 1.f / SAMPLE_RATE;
    // Blocks run from the note-on to the voice's end whatever the slice, so a block's ramps are
    // the same in every slice; only the writes are limited to [from, to).
    const int end = note.start + note.length + voice_tail(instrument);
    if (end <= strip.from || note.start >= strip.to) return;

    const Envelope amp = {p[P_ATTACK], p[P_DECAY], p[P_SUSTAIN], p[P_RELEASE]};
    const Envelope mod = {p[P_MOD_ATTACK], p[P_MOD_DECAY], p[P_MOD_SUSTAIN], p[P_MOD_RELEASE]};
    const float off = note.length * inv_fs;

    // Unison: voices spread evenly over the detune and the stereo width, power-normalised;
    // each starts at its own random phase (one voice starts at phase 0: a kick's sine must).
    int unison = int(p[P_UNISON]);
    if (unison < 1) unison = 1;
    if (unison > MAX_UNISON) unison = MAX_UNISON;
    const bool stereo = unison > 1 && p[P_WIDTH] > 0.f;
    float ratio[MAX_UNISON], gain_l[MAX_UNISON], gain_r[MAX_UNISON];
    unsigned phase1[MAX_UNISON], phase2[MAX_UNISON], inc1[MAX_UNISON], inc2[MAX_UNISON];
    Noise rng = {seed * 2654435761u + 12345u};
    const float norm = 1.f / sqrtf(float(unison));
    for (int u = 0; u < unison; ++u) {
        float x = unison > 1 ? 2.f * u / (unison - 1) - 1.f : 0.f;
        ratio[u] = exp2f(x * p[P_SPREAD] * (0.5f / 1200.f));
        float pan = x * p[P_WIDTH];
        gain_l[u] = norm * (stereo ? sqrtf(1.f - pan) : 1.f);
        gain_r[u] = norm * (stereo ? sqrtf(1.f + pan) : 1.f);
        rng.next();
        phase1[u] = unison > 1 ? rng.state : 0;
        rng.next();
        phase2[u] = unison > 1 ? rng.state : 0;
    }
    const float ratio_top = ratio[unison - 1] > ratio[0] ? ratio[unison - 1] : ratio[0];
    const float ratio2 = exp2f((p[P_OSC2_SEMI] + p[P_OSC2_CENTS] * 0.01f) * (1.f / 12.f));
    const int wave1 = int(p[P_OSC1]), wave2 = int(p[P_OSC2]);
    const float level1 = wave1 ? p[P_OSC1_LEVEL] : 0.f, level2 = wave2 ? p[P_OSC2_LEVEL] : 0.f;
    const int mode = int(p[P_FILTER]);
    const float cutoff = 69.f + 12.f * log2f(p[P_CUTOFF] * (1.f / 440.f)) +
                         p[P_KEY_TRACK] * (note.pitch - 60.f) + p[P_VEL_CUTOFF] * note.velocity;
    const float drive = p[P_DRIVE], drive_in = 1.f + 8.f * drive,
                drive_out = (1.f + drive) / drive_in;
    float pan_l = 1.f, pan_r = 1.f, send_delay = 0.f, send_reverb = 0.f;
    if (strip.song) {
        pan_l = sqrtf(1.f - p[P_PAN]);
        pan_r = sqrtf(1.f + p[P_PAN]);
        send_delay = 0.5f * p[P_DELAY_SEND];
        send_reverb = 0.5f * p[P_REVERB_SEND];
    }
    float* const bus_l = strip.bus[BUS_LEFT] - strip.base;
    float* const bus_r = strip.bus[BUS_RIGHT] - strip.base;
    float* const bus_d = strip.bus[BUS_DELAY] ? strip.bus[BUS_DELAY] - strip.base : 0;
    float* const bus_v = strip.bus[BUS_REVERB] ? strip.bus[BUS_REVERB] - strip.base : 0;

    Svf filter_l = {0, 0}, filter_r = {0, 0};
    SvfCoefficients fc;
    float gain0 = envelope_level(amp, 0, off) * note.velocity * burst_gain(p, 0) *
                  strip_gain(strip, p, note.start);
    float noise0 = p[P_NOISE];
    // What stays put for the whole note is worked out once (transcendentals are dear on x87):
    // the pitch without vibrato, glide or sweep, the filter without envelope, LFO or curve.
    const bool uses_lfo = p[P_VIBRATO] != 0.f || p[P_PWM] != 0.f || p[P_LFO_CUTOFF] != 0.f;
    const bool gliding = p[P_GLIDE] > 0.f && note.from != note.pitch;
    const bool sweeping = p[P_SWEEP_TIME] > 0.f && p[P_SWEEP] != 0.f;
    const bool moving_pitch = p[P_VIBRATO] != 0.f || gliding || sweeping;
    const bool moving_cutoff = p[P_MOD_CUTOFF] != 0.f || p[P_LFO_CUTOFF] != 0.f ||
                               (strip.song && strip.track->curves[CURVE_CUTOFF].count);
    const float* table1 = tables.sine;
    const float* table2 = tables.sine;
    for (int b = note.start; b < end && b < strip.to; b += CONTROL_BLOCK) {
        const int n = end - b < CONTROL_BLOCK ? end - b : CONTROL_BLOCK;
        const bool first = b == note.start;
        const float t0 = (b - note.start) * inv_fs, t1 = t0 + n * inv_fs,
                    tm = t0 + 0.5f * n * inv_fs;
        // The LFO runs on the song's clock (free-running: a pad's movement continues across
        // notes), phase from the absolute frame.
        float lfo = 0.f;
        if (uses_lfo) {
            float cycles = p[P_LFO_RATE] * (float(b) * inv_fs);
            lfo = sinf(2.f * PI * (cycles - floorf(cycles)));
        }
        if (first || moving_pitch) {
            float pitch = note.pitch + p[P_VIBRATO] * 0.01f * lfo;
            if (gliding) pitch += (note.from - note.pitch) * exp2f(-LN100_LOG2E * tm / p[P_GLIDE]);
            if (sweeping) pitch += p[P_SWEEP] * exp2f(-LN100_LOG2E * tm / p[P_SWEEP_TIME]);
            const float hz = note_hz(pitch);
            table1 = wave_table(tables, wave1, hz * ratio_top);
            table2 = wave_table(tables, wave2, hz * ratio_top * ratio2);
            for (int u = 0; u < unison; ++u) {
                inc1[u] = phase_increment(hz * ratio[u]);
                inc2[u] = phase_increment(hz * ratio[u] * ratio2);
            }
        }
        float width = p[P_PW] + p[P_PWM] * 0.5f * lfo;
        width = width < 0.02f ? 0.02f : width > 0.98f ? 0.98f : width;
        const unsigned pw = unsigned(int(width * 2147483648.f)) << 1;
        if (mode) {
            if (first || moving_cutoff) {
                float c = cutoff + p[P_LFO_CUTOFF] * lfo;
                if (p[P_MOD_CUTOFF] != 0.f) c += p[P_MOD_CUTOFF] * envelope_level(mod, tm, off);
                if (strip.song) c += curve_value(strip.track->curves[CURVE_CUTOFF], b);
                svf_coefficients(fc, mode, note_hz(c), p[P_RESONANCE]);
            }
            filter_l.s1 = flush_denormal(filter_l.s1);
            filter_l.s2 = flush_denormal(filter_l.s2);
            filter_r.s1 = flush_denormal(filter_r.s1);
            filter_r.s2 = flush_denormal(filter_r.s2);
        }
        float noise1 = p[P_NOISE];
        if (p[P_NOISE_DECAY] > 0.f) noise1 *= exp2f(-LN100_LOG2E * t1 / p[P_NOISE_DECAY]);
        const float gain1 = envelope_level(amp, t1, off) * note.velocity * burst_gain(p, t1) *
                            strip_gain(strip, p, b + n);

        float left[CONTROL_BLOCK], right[CONTROL_BLOCK];
        const float noise_step = (noise1 - noise0) / n;
        float noise = noise0;
        for (int i = 0; i < n; ++i) {
            float l = 0.f, r = 0.f;
            for (int u = 0; u < unison; ++u) {
                float s = wave_read(table1, phase1[u]);
                if (wave1 == WAVE_PULSE) s -= wave_read(table1, phase1[u] + pw);
                s *= level1;
                if (wave2) {
                    float s2 = wave_read(table2, phase2[u]);
                    if (wave2 == WAVE_PULSE) s2 -= wave_read(table2, phase2[u] + pw);
                    s += level2 * s2;
                }
                phase1[u] += inc1[u];
                phase2[u] += inc2[u];
                l += s * gain_l[u];
                r += s * gain_r[u];
            }
            noise += noise_step;
            if (noise != 0.f) {
                float z = noise * rng.next();
                l += z;
                r += z;
            }
            if (mode) {
                l = svf_process(filter_l, fc, l);
                r = stereo ? svf_process(filter_r, fc, r) : l;
            }
            if (drive > 0.f) {
                l = soft_clip(l * drive_in) * drive_out;
                r = stereo ? soft_clip(r * drive_in) * drive_out : l;
            }
            left[i] = l;
            right[i] = r;
        }
        noise0 = noise1;

        // Into the buses: the gain ramps linearly across the block.
        const float gain_step = (gain1 - gain0) / n;
        float g = gain0;
        for (int i = 0; i < n; ++i) {
            g += gain_step;
            int frame = b + i;
            if (frame < strip.from || frame >= strip.to) continue;
            float l = left[i] * g, r = right[i] * g;
            bus_l[frame] += l * pan_l;
            bus_r[frame] += r * pan_r;
            if (bus_d) bus_d[frame] += (l + r) * send_delay;
            if (bus_v) bus_v[frame] += (l + r) * send_reverb;
        }
        gain0 = gain1;
    }
}

// What a note costs to synthesise per frame, roughly: oscillator reads and filters.
float note_cost(const Instrument& instrument)
{
    const float* p = instrument.p;
    float oscillators = (p[P_OSC1] == WAVE_PULSE ? 2.f : 1.f) + (p[P_OSC2] == WAVE_PULSE ? 2.f
                                                                 : p[P_OSC2] > 0.f       ? 1.f
                                                                                         : 0.f);
    float filters = p[P_FILTER] > 0.f ? (p[P_UNISON] > 1.f && p[P_WIDTH] > 0.f ? 2.f : 1.f) : 0.f;
    return 2.f + p[P_UNISON] * oscillators + 2.f * filters;
}

struct Share {
    RenderJob* job;
    int index;
};
void dry_share(void* share)
{
    Share& s = *static_cast<Share*>(share);
    render_dry(*s.job, s.index);
}
void wet_share(void* share)
{
    Share& s = *static_cast<Share*>(share);
    render_wet(*s.job, s.index);
}

} // namespace

int voice_tail(const Instrument& instrument)
{
    return int(2.f * instrument.p[P_RELEASE] * SAMPLE_RATE) + CONTROL_BLOCK;
}

void render_voice(const WaveTables& tables, const Instrument& instrument, const Note& note,
                  float* left, float* right, int frames)
{
    Strip strip = {{left, right, 0, 0}, note.start, note.start, note.start + frames, 0, 0, 1.f};
    render_note(tables, instrument, note, 1, strip);
}

void render_begin(RenderJob& job, const Song& song, const WaveTables& tables, int first, int end,
                  int parts, short* out)
{
    memset(&job, 0, sizeof job);
    job.song = &song;
    job.tables = &tables;
    job.first = first;
    job.end = end;
    job.pre = first - int(RENDER_PREROLL * SAMPLE_RATE);
    if (job.pre < 0) job.pre = 0;
    job.post = end + int(RENDER_POSTROLL * SAMPLE_RATE);
    if (job.post > song.frames) job.post = song.frames;
    if (job.post < end) job.post = end;
    job.parts = parts < 1 ? 1 : parts > RENDER_MAX_PARTS ? RENDER_MAX_PARTS : parts;
    job.out = out;
    int frames = job.post - job.pre;
    for (int b = 0; b < BUS_COUNT; ++b) {
        job.bus[b] = new float[frames];
        memset(job.bus[b], 0, sizeof(float) * frames);
    }

    // Slices of equal cost: the notes' cost summed per quarter second, cut at equal shares.
    const int BIN = SAMPLE_RATE / 4;
    int bins = frames / BIN + 1;
    float* cost = new float[bins];
    memset(cost, 0, sizeof(float) * bins);
    float total = 0;
    for (int t = 0; t < song.track_count; ++t) {
        const Track& track = song.tracks[t];
        const Instrument& instrument = song.instruments[track.instrument];
        float c = note_cost(instrument);
        for (int i = 0; i < track.note_count; ++i) {
            const Note& note = track.notes[i];
            int a = note.start - job.pre, z = a + note.length + voice_tail(instrument);
            a = a < 0 ? 0 : a;
            z = z > frames ? frames : z;
            for (int k = a / BIN; a < z; ++k, a = k * BIN) {
                int e = (k + 1) * BIN < z ? (k + 1) * BIN : z;
                cost[k] += c * (e - a);
                total += c * (e - a);
            }
        }
    }
    job.bound[0] = job.pre;
    float running = 0;
    for (int k = 0, part = 1; k < bins && part < job.parts; ++k) {
        running += cost[k];
        while (part < job.parts && running >= total * part / job.parts)
            job.bound[part++] =
                job.pre + (k + 1) * BIN < job.post ? job.pre + (k + 1) * BIN : job.post;
    }
    for (int part = 1; part < job.parts; ++part)
        if (job.bound[part] < job.bound[part - 1]) job.bound[part] = job.bound[part - 1];
    job.bound[job.parts] = job.post;
    delete[] cost;
}

void render_dry(RenderJob& job, int part)
{
    const Song& song = *job.song;
    Strip strip = {{job.bus[0], job.bus[1], job.bus[2], job.bus[3]},
                   job.pre,
                   job.bound[part],
                   job.bound[part + 1],
                   &song,
                   0};
    for (int t = 0; t < song.track_count; ++t) {
        const Track& track = song.tracks[t];
        const Instrument& instrument = song.instruments[track.instrument];
        strip.track = &track;
        strip.volume = db_gain(instrument.p[P_VOLUME]);
        int tail = voice_tail(instrument);
        for (int i = 0; i < track.note_count && track.notes[i].start < strip.to; ++i) {
            const Note& note = track.notes[i];
            if (note.start + note.length + tail > strip.from)
                render_note(*job.tables, instrument, note, unsigned(t << 16 | i), strip);
        }
        job.done[part] = 1000 * (t + 1) / song.track_count;
    }
}

void render_wet(RenderJob& job, int side)
{
    const Song& song = *job.song;
    const float* p = song.p;
    Delay delay;
    int length = int(p[side ? P_DELAY_RIGHT : P_DELAY_LEFT] * FRAMES_PER_BEAT + 0.5f);
    delay_init(delay, length > 0 ? length : 1, p[P_DELAY_FEEDBACK], p[P_DELAY_DAMP]);
    Reverb* reverb = new Reverb;
    reverb_init(*reverb, side, p[P_REVERB_TIME], p[P_REVERB_DAMP]);
    DcBlocker dc = {0, 0};
    const float master = db_gain(p[P_MASTER]);
    float* mix = job.bus[side]; // the dry bus becomes this side's mix, in place
    const float* to_delay = job.bus[BUS_DELAY];
    const float* to_reverb = job.bus[BUS_REVERB];
    int frames = job.post - job.pre;
    for (int i = 0; i < frames; ++i) {
        float x =
            mix[i] + delay_process(delay, to_delay[i]) + reverb_process(*reverb, to_reverb[i]);
        mix[i] = dc_block(dc, x * master);
        if (!(i & 0xffff)) job.done[RENDER_MAX_PARTS + side] = int(900.f * i / frames);
    }
    delete reverb;
    delay_free(delay);
    float* gain = new float[frames];
    limit(mix, gain, frames);
    delete[] gain;
    short* out = job.out + 2 * (job.pre - job.first) + side;
    for (int i = job.first - job.pre; i < job.end - job.pre; ++i) out[2 * i] = to_pcm16(mix[i]);
    job.done[RENDER_MAX_PARTS + side] = 1000;
}

void render_end(RenderJob& job)
{
    for (int b = 0; b < BUS_COUNT; ++b) {
        delete[] job.bus[b];
        job.bus[b] = 0;
    }
}

void render_run(RenderJob& job)
{
    Share shares[RENDER_MAX_PARTS];
    Worker* workers[RENDER_MAX_PARTS];
    for (int k = 1; k < job.parts; ++k) {
        shares[k].job = &job;
        shares[k].index = k;
        workers[k] = worker_start(dry_share, &shares[k]);
        if (!workers[k]) render_dry(job, k); // no thread: do it here
    }
    render_dry(job, 0);
    for (int k = 1; k < job.parts; ++k)
        if (workers[k]) worker_join(workers[k], -1);
    shares[0].job = &job;
    shares[0].index = 1;
    Worker* right = job.parts > 1 ? worker_start(wet_share, &shares[0]) : 0;
    render_wet(job, 0);
    if (right)
        worker_join(right, -1);
    else
        render_wet(job, 1);
}

float render_progress(const RenderJob& job)
{
    if (!job.parts) return 0.f;
    int dry = 0;
    for (int k = 0; k < job.parts; ++k) dry += job.done[k];
    int wet = job.done[RENDER_MAX_PARTS] + job.done[RENDER_MAX_PARTS + 1];
    return (0.8f * dry / job.parts + 0.1f * wet) * 0.001f;
}
