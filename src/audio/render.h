// The synth: a decoded song (song.h) rendered into 16-bit stereo, on as many threads as the
// platform gives (workers.h).
//
// Two stages. Dry: every note is a voice of its own, synthesised from its note-on (so any slice
// of time renders on its own and gives the same samples as a whole render: the slices are
// what the threads share) and added, through its track's channel strip (volume curve, pan,
// sidechain ducking), to four buses: dry left, dry right, delay send, reverb send. Wet: per
// stereo side (a thread each), the delay and the reverb on the sends, the master level, a DC
// blocker and the look-ahead limiter (dsp.h), into the interleaved output.
//
// A host may render any span [first, end): the dry stage starts RENDER_PREROLL seconds earlier
// so the effects' tails that reach into the span are there (an echo or a tail older than that
// is below -90 dB); render [0, song.frames) is the whole song, bit for bit the same whatever the
// thread count.
#pragma once
#include "audio/song.h"

const int RENDER_MAX_PARTS = 8;
const float RENDER_PREROLL = 8.f;
const float RENDER_POSTROLL = 0.05f; // the limiter looks ahead (a few milliseconds matter)
enum { BUS_LEFT, BUS_RIGHT, BUS_DELAY, BUS_REVERB, BUS_COUNT };

struct RenderJob {
    const Song* song;
    const WaveTables* tables;
    int first, end;                  // the output span, frames
    int pre, post;                   // the buses: first - preroll .. end + postroll (in the song)
    int parts;                       // dry slices, one per thread
    int bound[RENDER_MAX_PARTS + 1]; // slice k renders frames [bound[k], bound[k + 1])
    float* bus[BUS_COUNT];           // frames [pre, post)
    short* out;                      // (end - first) interleaved stereo frames
    volatile int done[RENDER_MAX_PARTS + 2]; // frames finished per slice and per side (progress)
};

// Prepares a render of [first, end) of `song` into `out` (2 * (end - first) samples) on
// `parts` threads: allocates the buses, balances the slices by the notes' cost.
void render_begin(RenderJob& job, const Song& song, const WaveTables& tables, int first, int end,
                  int parts, short* out);
void render_dry(RenderJob& job, int part);
void render_wet(RenderJob& job, int side);
void render_end(RenderJob& job); // frees the buses
// render_begin's job through both stages, starting job.parts - 1 workers and doing a share
// itself; returns when the output is complete.
void render_run(RenderJob& job);
float render_progress(const RenderJob& job); // 0 .. 1, from any thread

// One note of `instrument` through the voice alone (no channel strip): adds frames [0, frames)
// from its note-on to left and right. For the tests of the DSP parts.
void render_voice(const WaveTables& tables, const Instrument& instrument, const Note& note,
                  float* left, float* right, int frames);
// Frames after note-off until the voice has died away (-80 dB).
int voice_tail(const Instrument& instrument);
