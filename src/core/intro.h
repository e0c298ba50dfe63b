// The intro's core: platform independent. The Win32 exe, the headless runner and the tests all
// link this same code; none of it includes a platform header. Data flows one way:
// generate (content) -> precompute (IBL) -> per frame: evaluate (scene) -> passes (render).
#pragma once
#include "config.h"
#include "render/frame_targets.h"
#include "render/viewport.h"
#include "render/world.h"

// The precalc stages, in the order init runs them. `bench` times each one; each has its share
// of the loading bar (intro.cpp, STAGE_SHARE).
enum PrecalcStage {
    STAGE_TEXTURES,   // procedural material maps
    STAGE_MESHES,     // sweep meshes, hand-made bodies, room
    STAGE_ANIMATION,  // the story's keyframes: authored keys and the walk merged into one animation
    STAGE_PROBE,      // six renders of the room into each group's environment cube map
    STAGE_IRRADIANCE, // diffuse convolution (eq. 3.1)
    STAGE_PREFILTER,  // GGX pre-filtered mips
    STAGE_BRDF_LUT,   // split-sum lookup table (eq. 3.2-3.4)
    STAGE_SCENE,      // what the scene adds and draws (src/scenes)
    STAGE_SHADOWS,    // the static lights' shadow cubes of the scene's static drawables
    STAGE_OCCLUSION,  // the static drawables' occupancy volume (ambient occlusion)
    STAGE_SONG,       // waits for the song (src/audio), rendered on worker threads since init began
    STAGE_COUNT
};

// Called during precalc: at the start of each stage (fraction = share of the whole precalc done
// so far), possibly again within a long stage, and once more with stage == STAGE_COUNT,
// fraction 1, at the end. Returning false aborts the precalc (Escape pressed); init then
// returns false.
typedef bool (*ProgressFn)(int stage, float fraction, void* user);

struct Scene;

namespace intro {

// Generates content, precomputes lighting and builds `scene` (a row of src/scenes' table;
// the exe passes SCENES[0], the intro). Needs a current GL 4.6 context with `gl` loaded.
bool init(const Scene& scene, ProgressFn progress, void* user);

// Renders the instant `time` (seconds, clamped to [0, duration]) into the framebuffer bound at
// the call, letterboxed inside `viewport`.
void frame(float time, const Viewport& viewport);

// Length of the timeline in seconds; the exe exits when it is reached.
float duration();

// What init built, for `intro-headless info` and the tests. Valid after init.
struct Stats {
    int lights, textures, meshes, triangles, joints, keyframes, shader_bytes;
};
const Stats& stats();

// The image based lighting maps init built (render/world.h), for `intro-headless dump` and
// the tests.
const IblMaps& lighting();

#if INTRO_HOST_GL
// What init built and the last frame's targets, for the tests and the runner's checks.
World& the_world();
const FrameTargets& frame_targets();
#endif

// A progress bar in the bound framebuffer (used by the platform's ProgressFn).
void draw_loading_bar(float fraction, const Viewport& viewport);

} // namespace intro
