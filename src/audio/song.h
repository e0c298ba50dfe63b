// The player's half of the song: the compiled byte stream (tools/songc) decoded into notes on
// the sample grid, instruments as values, automation curves and the sidechain's curve.
//
// The stream, byte by byte (every count and index is one byte; songc checks the limits). It is
// split into streams of like bytes, which is what the exe packer's context models squeeze best:
//   track count T, instrument count I, pattern count P, bars
//   SONG_PARAM_COUNT song parameters (synth_params.h order)
//   I x INSTRUMENT_PARAM_COUNT instrument parameters, parameter-major (every instrument's first
//     parameter, then every instrument's second, ...)
//   P pattern lengths in steps (16 to a bar), P event counts
//   for all events of all patterns, in order, four streams of E bytes each:
//     step delta from the previous event of its pattern (the first: from the pattern's start),
//     note (MIDI 0..127; 255: the instrument's NOTE), length in steps, velocity 0..9
//   T track instruments, T placement counts; for all placements of all tracks, four streams:
//     bars since the end of the previous placement, pattern, transpose + 128, repeats
//   for each track, its cutoff curve then its volume curve: a point count, then that many step
//     deltas (from the previous point; the first from the song's start), then that many values
//     (cutoff: semitones as SEMI, volume: decibels as DB; see synth_params.h)
// Times become frames here: a step is a sixteenth note, tempo from content/tempo.h.
#pragma once
#include "audio/dsp.h"
#include "audio/synth_params.h"
#include "content/tempo.h"

const int STEPS_PER_BEAT = 4;
const int FRAMES_PER_BEAT = SAMPLE_RATE * 60 / TEMPO_BPM;
static_assert(SAMPLE_RATE * 60 % TEMPO_BPM == 0, "a beat is a whole number of frames");
inline int step_frame(int step) { return step * FRAMES_PER_BEAT / STEPS_PER_BEAT; }

struct Note {
    int start, length; // frames
    float pitch;       // MIDI note
    float from;        // the pitch it glides from (= pitch without portamento)
    float velocity;    // 0.1 .. 1
};
// Piecewise linear in time; before the first point its value, after the last the last value;
// without points, 0.
struct CurvePoint {
    int frame;
    float value;
};
struct Curve {
    int count;
    CurvePoint* points;
};
float curve_value(const Curve& curve, int frame);
enum { CURVE_CUTOFF, CURVE_VOLUME, CURVE_COUNT };

struct Instrument {
    float p[INSTRUMENT_PARAM_COUNT]; // in the text's units (seconds, Hz, semitones, dB, ...)
};
struct Track {
    int instrument;
    int note_count;
    Note* notes; // by start
    Curve curves[CURVE_COUNT];
};
struct Song {
    float p[SONG_PARAM_COUNT];
    int bars, frames;
    int track_count, instrument_count;
    Track* tracks;
    Instrument* instruments;
    // The sidechain: 1 when a note of the DUCK_SOURCE track starts (reached after DUCK_ATTACK),
    // back to 0 after DUCK_RELEASE; one value per CONTROL_BLOCK frames.
    float* duck;
    int duck_blocks;
};

// Decodes `size` bytes into `song` (allocating). False for a stream that is cut short or names
// something that is not there (songc never writes one; the check keeps a bad file from
// crashing a host that loads song files).
bool song_decode(const unsigned char* data, int size, Song& song);
void song_free(Song& song);
float param_value(int kind, int byte);
float duck_level(const Song& song, int frame);
