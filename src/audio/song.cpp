// The player: the compiled song (song.h describes the stream) decoded into notes on the sample
// grid. Runs once per song load (precalc, or a host re-loading an edited song).
#include "audio/song.h"
#include <math.h>
#include <string.h>

namespace {

#define PARAM_KIND(name, kind, value) K_##kind,
const unsigned char INSTRUMENT_KINDS[] = {INSTRUMENT_PARAMS(PARAM_KIND)};
const unsigned char SONG_KINDS[] = {SONG_PARAMS(PARAM_KIND)};
#undef PARAM_KIND

// Reads bytes; past the end it yields zeros and remembers that the stream was short.
struct Reader {
    const unsigned char* data;
    int size, pos;
    bool bad;
    int next() { return pos < size ? data[pos++] : (bad = true, 0); }
    const unsigned char* take(int n)
    {
        if (n > size - pos) {
            bad = true;
            return data;
        }
        pos += n;
        return data + pos - n;
    }
};

int sum(const unsigned char* bytes, int n)
{
    int total = 0;
    for (int i = 0; i < n; ++i) total += bytes[i];
    return total;
}

// The sidechain's shape, `frames` after a trigger: a linear rise to 1 over the attack, then
// (1 - u)^2 over the release: a fast duck and a smooth recovery, no exp() per block.
float duck_shape(const Song& song, int frames)
{
    float t = float(frames) * (1.f / SAMPLE_RATE);
    float attack = song.p[P_DUCK_ATTACK], release = song.p[P_DUCK_RELEASE];
    if (t < attack) return t / attack;
    float u = (t - attack) / release;
    return u < 1.f ? (1.f - u) * (1.f - u) : 0.f;
}

} // namespace

float param_value(int kind, int b)
{
    switch (kind) {
    case K_TIME: return b ? 0.0005f * exp2f(b * (1.f / 16)) : 0.f;
    case K_LEVEL: return b * (1.f / 255);
    case K_PAN: return (b - 128) * (1.f / 127);
    case K_SEMI: return (b - 128) * 0.5f;
    case K_CENTS: return float(b - 128);
    case K_HZ: return 20.f * exp2f(b * (1.f / 24));
    case K_RATE: return 0.01f * exp2f(b * (1.f / 16));
    case K_DB: return (b - 200) * 0.25f;
    case K_BEATS: return b * (1.f / 16);
    default: return float(b); // wave, filter, count, note, track
    }
}

float curve_value(const Curve& c, int frame)
{
    if (!c.count) return 0.f;
    const CurvePoint* p = c.points;
    if (frame <= p[0].frame) return p[0].value;
    for (int i = 1; i < c.count; ++i)
        if (frame < p[i].frame)
            return p[i - 1].value + (p[i].value - p[i - 1].value) * float(frame - p[i - 1].frame) /
                                        float(p[i].frame - p[i - 1].frame);
    return p[c.count - 1].value;
}

float duck_level(const Song& song, int frame)
{
    int block = frame / CONTROL_BLOCK;
    if (!song.duck || block < 0) return 0.f;
    return song.duck[block < song.duck_blocks ? block : song.duck_blocks - 1];
}

bool song_decode(const unsigned char* data, int size, Song& song)
{
    memset(&song, 0, sizeof song);
    Reader r = {data, size, 0, false};
    int track_count = r.next(), instrument_count = r.next(), pattern_count = r.next();
    song.bars = r.next();
    song.frames = step_frame(song.bars * BEATS_PER_BAR * STEPS_PER_BEAT);
    for (int i = 0; i < SONG_PARAM_COUNT; ++i) song.p[i] = param_value(SONG_KINDS[i], r.next());
    song.instrument_count = instrument_count;
    song.instruments = new Instrument[instrument_count + 1];
    for (int p = 0; p < INSTRUMENT_PARAM_COUNT; ++p)
        for (int i = 0; i < instrument_count; ++i)
            song.instruments[i].p[p] = param_value(INSTRUMENT_KINDS[p], r.next());

    const unsigned char* lengths = r.take(pattern_count);
    const unsigned char* counts = r.take(pattern_count);
    if (r.bad) return false;
    int* first = new int[pattern_count + 1];
    first[0] = 0;
    for (int p = 0; p < pattern_count; ++p) first[p + 1] = first[p] + counts[p];
    int events = first[pattern_count];
    const unsigned char* deltas = r.take(events);
    const unsigned char* notes = r.take(events);
    const unsigned char* durations = r.take(events);
    const unsigned char* velocities = r.take(events);
    const unsigned char* track_instruments = r.take(track_count);
    const unsigned char* placement_counts = r.take(track_count);
    int placements = r.bad ? 0 : sum(placement_counts, track_count);
    const unsigned char* gaps = r.take(placements);
    const unsigned char* patterns = r.take(placements);
    const unsigned char* transposes = r.take(placements);
    const unsigned char* repeats = r.take(placements);

    song.track_count = track_count;
    song.tracks = new Track[track_count + 1];
    memset(song.tracks, 0, sizeof(Track) * (track_count + 1));
    for (int t = 0, k0 = 0; t < track_count && !r.bad; ++t) {
        Track& track = song.tracks[t];
        track.instrument = track_instruments[t];
        if (track.instrument >= instrument_count) r.bad = true;
        int k1 = k0 + placement_counts[t], n = 0;
        for (int k = k0; k < k1; ++k) {
            if (patterns[k] >= pattern_count)
                r.bad = true;
            else
                n += counts[patterns[k]] * repeats[k];
        }
        if (r.bad) break;
        track.notes = new Note[n + 1];
        const float* ip = song.instruments[track.instrument].p;
        int step = 0;
        n = 0;
        for (int k = k0; k < k1; ++k) {
            step += gaps[k] * BEATS_PER_BAR * STEPS_PER_BEAT;
            int pattern = patterns[k];
            for (int rep = 0; rep < repeats[k]; ++rep, step += lengths[pattern]) {
                for (int e = first[pattern], s = step; e < first[pattern + 1]; ++e) {
                    Note& note = track.notes[n++];
                    s += deltas[e];
                    note.start = step_frame(s);
                    note.length = step_frame(s + durations[e]) - note.start;
                    note.pitch =
                        notes[e] == 255 ? ip[P_NOTE] : float(notes[e] + transposes[k] - 128);
                    note.velocity = (velocities[e] + 1) * 0.1f;
                }
            }
        }
        track.note_count = n;
        k0 = k1;
        // Portamento: a note that starts while the previous one still sounds glides from it.
        for (int i = 0; i < n; ++i) {
            Note& note = track.notes[i];
            note.from = note.pitch;
            if (i && ip[P_GLIDE] > 0.f) {
                const Note& previous = track.notes[i - 1];
                if (previous.start < note.start && previous.start + previous.length >= note.start)
                    note.from = previous.pitch;
            }
        }
        for (int c = 0; c < CURVE_COUNT; ++c) {
            Curve& curve = track.curves[c];
            curve.count = r.next();
            const unsigned char* steps = r.take(curve.count);
            const unsigned char* values = r.take(curve.count);
            curve.points = new CurvePoint[curve.count + 1];
            for (int i = 0, s = 0; i < curve.count && !r.bad; ++i) {
                s += steps[i];
                curve.points[i].frame = step_frame(s);
                curve.points[i].value = param_value(c == CURVE_CUTOFF ? K_SEMI : K_DB, values[i]);
            }
        }
    }
    delete[] first;
    int source = int(song.p[P_DUCK_SOURCE]);
    if (r.bad || source >= track_count) {
        song_free(song);
        return false;
    }

    song.duck_blocks = song.frames / CONTROL_BLOCK + 1;
    song.duck = new float[song.duck_blocks];
    const Track& kick = song.tracks[source];
    for (int b = 0, i = -1; b < song.duck_blocks; ++b) {
        int frame = b * CONTROL_BLOCK;
        while (i + 1 < kick.note_count && kick.notes[i + 1].start <= frame) ++i;
        song.duck[b] = i < 0 ? 0.f : duck_shape(song, frame - kick.notes[i].start);
    }
    return true;
}

void song_free(Song& song)
{
    for (int t = 0; t < song.track_count && song.tracks; ++t) {
        delete[] song.tracks[t].notes;
        for (int c = 0; c < CURVE_COUNT; ++c) delete[] song.tracks[t].curves[c].points;
    }
    delete[] song.tracks;
    delete[] song.instruments;
    delete[] song.duck;
    memset(&song, 0, sizeof song);
}
