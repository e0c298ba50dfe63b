// The intro's core: platform independent. The Win32 exe, the headless runner and the tests all
// link this same code; none of it includes a platform header. Data flows one way:
// content (generate) -> precompute (IBL) -> per frame (animate -> render -> post).
#pragma once

struct Viewport {
    int x, y, width, height;
};

// The precalc stages, in the order init runs them. `bench` times each one.
enum PrecalcStage {
    STAGE_TEXTURES,   // procedural material maps
    STAGE_MESHES,     // sweep meshes, hand-made bodies, room
    STAGE_PROBE,      // six renders of the room into the environment cube map
    STAGE_IRRADIANCE, // diffuse convolution (eq. 3.1)
    STAGE_PREFILTER,  // GGX pre-filtered mips
    STAGE_BRDF_LUT,   // split-sum lookup table (eq. 3.2-3.4)
    STAGE_COUNT
};

// Called during precalc: at the start of each stage (fraction = share of the whole precalc done
// so far), possibly again within a long stage, and once more with stage == STAGE_COUNT,
// fraction 1, at the end. Returning false
// aborts the precalc (Escape pressed); init then returns false.
typedef bool (*ProgressFn)(int stage, float fraction, void* user);

enum SceneId {
    SCENE_INTRO = 0,     // the intro's timeline
    SCENE_MATERIALS = 1, // roughness x metalness sphere grid (thesis fig. 2.16)
    SCENE_ROBOT = 2,     // the content on its own: robot in bind pose, all lights on, fixed
                         // cameras by instant: [0,1) front, [1,2) side, [2,..) floor and wall
    SCENE_COUNT
};

namespace intro {

// Generates content and precomputes lighting. Needs a current GL 4.6 context with `gl` loaded.
bool init(SceneId scene, ProgressFn progress, void* user);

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

// The image based lighting textures init built (GL names), for `intro-headless dump` and the
// tests: the room's probe cube (PROBE_SIZE, RGBA16F, full mip chain), its irradiance cube and
// pre-filtered cube (PREFILTER_LEVELS mips), the BRDF table (src/precompute/ibl.h has their
// layouts), and the same three cubes of the corridor's probe (src/config.h, lighting).
struct Lighting {
    unsigned probe, irradiance, prefiltered, brdf_lut;
    unsigned corridor_probe, corridor_irradiance, corridor_prefiltered;
};
const Lighting& lighting();

// A progress bar in the bound framebuffer (used by the platform's ProgressFn).
void draw_loading_bar(float fraction, const Viewport& viewport);

// The letterboxed 16:9 rectangle inside `outer`.
Viewport letterbox(const Viewport& outer);

}  // namespace intro
