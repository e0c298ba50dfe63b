// What the story's compiled data (story_data.h, written by tools/storyc) is written in: the
// macros that quantise its values at compile time (a value that does not fit the stream's byte
// is a compile error at story.txt's line), and the named beats' record. story.cpp includes
// it before story_data.h; so does what build/intro-edit compiles when the story is saved, so
// the reloaded story is read by these same definitions.
#pragma once
#include "animation/animation.h"
#include "animation/walk.h"
#include "config.h"

struct StoryBeatMark {
    const char* name;
    int eighths;
};

#define KEY(dt, n) (signed char)(dt), (signed char)(n)
#define CUT(dt, n) (signed char)(dt), (signed char)((n) | 0x80)
#define QUANT(v)   int((v) >= 0 ? (v) + 0.5f : (v)-0.5f)
#define P(m)       QUANT((m) / ANIM_POSITION_UNIT)
#define A(deg)     QUANT((deg)*128.f / 180.f) // -180 <= deg < 180
enum { PX = 1, PY = 2, PZ = 4, RX = 8, RY = 16, RZ = 32 };

#if INTRO_EDIT
// A story's data, as story_data.h defines it (build/intro-edit, src/platform/edit/story_file).
struct StoryData {
    const signed char* keys;
    int key_bytes;
    const unsigned char* events; // 3 bytes each
    int event_count;
    const StoryBeatMark* beats;
    int beat_count;
    int length_eighths;
    void (*walk_parameters)(Walk& walk);
};
// Puts `data` in force (it must stay valid); the animation, its cuts and the walk are rebuilt
// at their next use. The title and credits stay the build's.
void story_edit_load(const StoryData& data);
#endif
