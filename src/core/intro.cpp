// Orchestration only: init runs generate -> precompute -> the scene's build; frame runs
// evaluate -> the passes. What each step does lives in its own folder.
#include "core/intro.h"
#include "audio/soundtrack.h"
#include "config.h"
#include "content/content.h"
#include "content/tempo.h"
#include "core/edit.h"
#include "core/stats.h"
#include "precompute/ibl.h"
#include "precompute/occlusion.h"
#include "render/aa_pass.h"
#include "render/bloom_pass.h"
#include "render/frame_targets.h"
#include "render/loading_bar.h"
#include "render/overlay_pass.h"
#include "render/post_pass.h"
#include "render/probe_pass.h"
#include "render/scene_pass.h"
#include "render/shadow_pass.h"
#include "render/value_check_pass.h"
#include "scenes/scene.h"
#include <string.h>

#if INTRO_STATS
intro::Stats intro_stats;
#endif

namespace {

const Scene* scene;
World world;
FrameTargets targets;
#if INTRO_EDIT
const EditFrame* edit;
FrameInputs edit_inputs;
#endif

// The frame's passes, in order. A pass reads the world and the frame's inputs and draws into
// the targets it owns or the previous passes left; adding one is a file in src/render/ and a
// line here.
typedef void (*Pass)(const World& world, const FrameInputs& frame, FrameTargets& targets);
const Pass PASSES[] = {
    shadow_pass, // the robot into the shadow cubes of the lights that light it most
    scene_pass,  // the PBR scene into the HDR target
    bloom_pass,  // the HDR target's glow: a mip chain down and up
#if INTRO_HOST_GL
    value_check_pass, // NaN / Inf / absurd-value markers, where the runner switches them on
#endif
    post_pass,    // bloom mixed in, exposure, tone curve, grading
    aa_pass,      // FXAA into the caller's framebuffer
    overlay_pass, // text, the robot's view frame, flashes and fades over it
};

// Each stage's share of the loading bar, in percent (roughly its time on a slow machine).
const unsigned char STAGE_SHARE[STAGE_COUNT] = {35, 5, 5, 10, 10, 10, 5, 5, 5, 5, 5};

struct Precalc {
    ProgressFn progress;
    void* user;
    float done; // share of the precalc finished before the current stage
    int stage;

    // Starts `next` (STAGE_COUNT: the end); false if the user aborted.
    bool begin(int next)
    {
        if (next > 0) done += STAGE_SHARE[next - 1] * 0.01f;
        stage = next;
        return !progress || progress(next, next == STAGE_COUNT ? 1.f : done, user);
    }
    // Progress within the current stage: `part` of it done.
    bool within(float part)
    {
        return !progress || progress(stage, done + part * STAGE_SHARE[stage] * 0.01f, user);
    }
};

GpuMesh upload(Mesh& mesh)
{
    GpuMesh gpu = gpu_mesh_upload(mesh);
    mesh_free(mesh);
    return gpu;
}

// Reports progress per layer: the textures are the longest CPU stage, and Escape must work
// during precalc (the platform's callback pumps the window's messages).
bool generate_textures(Precalc& precalc)
{
    Materials& materials = world.content_materials;
    materials = materials_create(TEXTURE_SIZE, MATERIAL_COUNT);
    materials.lamp_layer = MAT_LAMP; // the lamps glow (render/materials.h)
    int bytes = TEXTURE_SIZE * TEXTURE_SIZE * 4;
    unsigned char* maps = new unsigned char[bytes * 3];
    for (int layer = 0; layer < MATERIAL_COUNT; ++layer) {
        content_generate_texture(layer, maps, maps + bytes, maps + 2 * bytes);
        materials_upload(materials, layer, maps, maps + 2 * bytes);
        if (!precalc.within(float(layer + 1) / MATERIAL_COUNT)) return false;
    }
    delete[] maps;
    materials_finish(materials);
    return true;
}

void generate_meshes()
{
    Mesh mesh = {};
    content_build_room(mesh);
    world.room = upload(mesh);
    content_build_robot(mesh);
    world.robot = upload(mesh);
}

} // namespace

namespace intro {

bool init(const Scene& the_scene, ProgressFn progress, void* user)
{
    scene = &the_scene;
    world = World();
    STAT(intro_stats = Stats());
    Precalc precalc = {progress, user, 0, 0};
    IblMaps& ibl = world.ibl;
    // generate (the song renders on worker threads meanwhile, leaving a processor to this
    // thread; STAGE_SONG waits for it)
    soundtrack_start(1);
    if (!precalc.begin(STAGE_TEXTURES)) return false;
    if (!scene_pass_init() || !post_pass_init() || !ibl_init()) return false;
    if (!overlay_pass_init()) return false;
    if (!shadow_pass_init() || !occlusion_init() || !bloom_pass_init() || !aa_pass_init())
        return false;
    if (!generate_textures(precalc)) return false;
    if (!precalc.begin(STAGE_MESHES)) return false;
    generate_meshes();
    if (!precalc.begin(STAGE_ANIMATION)) return false;
    STAT(intro_stats.keyframes = story_keyframe_count()); // (builds the animation)
    story_animation();
    // precompute
    if (!precalc.begin(STAGE_PROBE)) return false;
    for (int g = 0; g < LIGHT_GROUP_COUNT; ++g) {
        ibl.probe[g] = gl_cube_map(GL_RGBA16F, PROBE_SIZE, gl_mip_count(PROBE_SIZE));
        probe_pass(world, g, ibl.probe[g], PROBE_SIZE);
    }
    if (!precalc.begin(STAGE_IRRADIANCE)) return false;
    for (int g = 0; g < LIGHT_GROUP_COUNT; ++g)
        ibl.irradiance[g] = ibl_irradiance(ibl.probe[g], PROBE_SIZE);
    if (!precalc.begin(STAGE_PREFILTER)) return false;
    for (int g = 0; g < LIGHT_GROUP_COUNT; ++g)
        ibl.prefiltered[g] = ibl_prefilter(ibl.probe[g], PROBE_SIZE);
    if (!precalc.begin(STAGE_BRDF_LUT)) return false;
    ibl.brdf_lut = ibl_brdf_lut();
    // the scene
    if (!precalc.begin(STAGE_SCENE) || !scene->build(world)) return false;
    // what the scene's static geometry occludes
    if (!precalc.begin(STAGE_SHADOWS)) return false;
    shadow_bake(world);
    if (!precalc.begin(STAGE_OCCLUSION)) return false;
    occlusion_bake(world);
    STAT(intro_stats.lights = LIGHT_COUNT);
    STAT(intro_stats.joints = JOINT_COUNT);
    if (!precalc.begin(STAGE_SONG)) return false;
    while (!soundtrack_wait(15))
        if (!precalc.within(soundtrack_progress())) return false;
    return precalc.begin(STAGE_COUNT);
}

void frame(float time, const Viewport& viewport)
{
    if (viewport.width <= 0 || viewport.height <= 0) return; // minimised window
    FrameInputs inputs;
    scene->evaluate(time, inputs);
    inputs.music_time = time;
    inputs.music_beat = time * (1.f / seconds_per_beat());
    inputs.music_kick = soundtrack_kick(time);
#if INTRO_EDIT
    if (edit && edit->free_camera) inputs.eye = edit->eye, inputs.view = edit->view;
    if (edit) inputs.passes_off = edit->passes_off;
    edit_inputs = inputs;
#endif
    frame_targets_prepare(targets, viewport);
    for (Pass pass : PASSES) pass(world, inputs, targets);
}

#if INTRO_EDIT
void edit_set(const EditFrame* the_edit) { edit = the_edit; }
const FrameInputs& edit_last_inputs() { return edit_inputs; }
Viewport edit_box() { return targets.box; }

void edit_draw_text(const OverlayText* text, int count)
{
    FrameInputs inputs = FrameInputs(); // no fade, flash or HUD: only the lines
    for (int i = 0; i < count && i < OVERLAY_TEXT_MAX; ++i)
        inputs.text[inputs.text_count++] = text[i];
    overlay_pass(world, inputs, targets);
}
#endif

float duration() { return story_duration(); }

#if INTRO_STATS
const Stats& stats() { return intro_stats; }
#endif

const IblMaps& lighting() { return world.ibl; }

#if INTRO_HOST_GL
World& the_world() { return world; }
const FrameTargets& frame_targets() { return targets; }
#endif

void draw_loading_bar(float fraction, const Viewport& viewport)
{
    loading_bar_draw(fraction, viewport);
}

} // namespace intro
