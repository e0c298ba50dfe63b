// The intro's song as the player decodes it, rendering spans of it, and its sync with the story:
// the lamps and the footsteps on the beat (issue 12, item 7).
#include "animation/story.h"
#include "animation/walk.h"
#include "audio/render.h"
#include "audio/soundtrack.h"
#include "content/lights.h"
#include "content/tempo.h"
#include "song_data.h"
#include <gtest/gtest.h>
#include <math.h>
#include <stdlib.h>
#include <algorithm>
#include <vector>

namespace {

const double SYNC_TOLERANCE = 0.010; // seconds: "within 10 ms of a beat"

// Distance from t to the nearest beat of content/tempo.h, in seconds.
double off_beat(double t)
{
    double beats = t / seconds_per_beat();
    return fabs(beats - floor(beats + 0.5)) * seconds_per_beat();
}

struct Decoded {
    Song song;
    Decoded() { EXPECT_TRUE(song_decode(SONG_DATA, sizeof SONG_DATA, song)); }
    ~Decoded() { song_free(song); }
};

} // namespace

TEST(Song, IsAsLongAsTheTimelineAtTheOneTempo)
{
    Decoded d;
    EXPECT_EQ(d.song.bars, 40);
    EXPECT_EQ(d.song.frames, int(story_duration() * SAMPLE_RATE));
    EXPECT_EQ(d.song.frames, step_frame(d.song.bars * BEATS_PER_BAR * STEPS_PER_BEAT));
    EXPECT_EQ(FRAMES_PER_BEAT, int(seconds_per_beat() * SAMPLE_RATE));
    EXPECT_EQ(d.song.track_count, SONG_TRACK_COUNT);
    // Every note on the grid and inside the song.
    for (int t = 0; t < d.song.track_count; ++t)
        for (int i = 0; i < d.song.tracks[t].note_count; ++i) {
            const Note& n = d.song.tracks[t].notes[i];
            EXPECT_GE(n.start, 0);
            EXPECT_LE(n.start + n.length, d.song.frames);
            EXPECT_GT(n.length, 0);
        }
}

TEST(Song, ACutOrDamagedStreamIsRefusedWithoutACrash)
{
    for (size_t n = 0; n < sizeof SONG_DATA; ++n) {
        Song song;
        EXPECT_FALSE(song_decode(SONG_DATA, int(n), song)) << n << " bytes";
        song_free(song);
    }
    // Damaged bytes: whatever the decoder makes of them, it stays inside the stream.
    std::vector<unsigned char> bytes(SONG_DATA, SONG_DATA + sizeof SONG_DATA);
    srand(12);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<unsigned char> bad = bytes;
        for (int k = 0; k < 4; ++k) bad[rand() % bad.size()] = (unsigned char)rand();
        Song song;
        if (song_decode(bad.data(), int(bad.size()), song)) {
            for (int t = 0; t < song.track_count; ++t)
                ASSERT_LT(song.tracks[t].instrument, song.instrument_count);
        }
        song_free(song);
    }
}

TEST(Render, ASpanOfTheSongMatchesTheWholeRender)
{
    soundtrack_start(0);
    ASSERT_TRUE(soundtrack_wait(-1));
    const short* whole = soundtrack_pcm();
    Decoded d;
    WaveTables* tables = new WaveTables;
    wave_tables_build(*tables);
    // Inside the groove: delay and reverb tails reach into the span from before it.
    int first = 40 * SAMPLE_RATE + 123, end = 42 * SAMPLE_RATE;
    std::vector<short> span(2 * (end - first));
    RenderJob job;
    render_begin(job, d.song, *tables, first, end, 2, span.data());
    render_run(job);
    render_end(job);
    int worst = 0;
    for (size_t i = 0; i < span.size(); ++i)
        worst = std::max(worst, abs(span[i] - whole[2 * first + i]));
    EXPECT_LE(worst, 1) << "a span starts its effects " << RENDER_PREROLL << " s early";
    delete tables;
}

TEST(Soundtrack, KickCurveFollowsTheKicks)
{
    soundtrack_start(0);
    // The groove's first kick is on bar 18; nothing ducks in the opening.
    EXPECT_EQ(soundtrack_kick(8.f), 0.f);
    EXPECT_NEAR(soundtrack_kick(bar_time(18) + 0.01f), 1.f, 0.1f);
    EXPECT_LT(soundtrack_kick(bar_time(18, 0.95f)), 0.05f);
}

// ---- sync with the story ------------------------------------------------------------------------

TEST(Sync, CorridorLightsSwitchOnOnTheBeat)
{
    const Light* lights = light_table();
    int corridor = 0;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        if (lights[i].on_time == 0) continue; // on from the start
        ++corridor;
        EXPECT_LE(off_beat(lights[i].on_time), SYNC_TOLERANCE)
            << "light " << i << " switches on at " << lights[i].on_time << " s";
    }
    EXPECT_EQ(corridor, CORRIDOR_LIGHT_COUNT);
}

TEST(Sync, FootstepsLandOnTheBeat)
{
    // A contact: a foot becomes planted. Found on a 5 ms grid, then to a microsecond by
    // bisection, from walk_ankle_target's own `planted`.
    const Walk& walk = story_walk();
    int contacts = 0;
    for (int side = 0; side < 2; ++side) {
        bool was = true;
        walk_ankle_target(walk, side, walk_begin(walk), &was);
        for (double t = walk_begin(walk); t <= walk_end(walk) + 0.005; t += 0.005) {
            bool now;
            walk_ankle_target(walk, side, float(t), &now);
            if (now && !was) {
                double lo = t - 0.005, hi = t;
                for (int k = 0; k < 20; ++k) {
                    double mid = 0.5 * (lo + hi);
                    bool p;
                    walk_ankle_target(walk, side, float(mid), &p);
                    (p ? hi : lo) = mid;
                }
                ++contacts;
                EXPECT_LE(off_beat(hi), SYNC_TOLERANCE)
                    << (side ? "right" : "left") << " foot lands at " << hi << " s, "
                    << off_beat(hi) * 1000 << " ms off the beat";
            }
            was = now;
        }
    }
    EXPECT_EQ(contacts, walk.steps);
}

TEST(Sync, EveryLampHasItsSoundOnItsBeat)
{
    // The sound follows the picture: a lamp_ping note starts where each corridor light
    // switches on, and there is no lamp sound without a light.
    Decoded d;
    const Track& lamps = d.song.tracks[SONG_TRACK_LAMP_PING];
    const Light* lights = light_table();
    std::vector<double> on;
    for (int i = 0; i < LIGHT_COUNT; ++i)
        if (lights[i].on_time > 0) on.push_back(lights[i].on_time);
    ASSERT_EQ(lamps.note_count, int(on.size()));
    for (size_t i = 0; i < on.size(); ++i)
        EXPECT_NEAR(double(lamps.notes[i].start) / SAMPLE_RATE, on[i], SYNC_TOLERANCE)
            << "lamp " << i;
}
