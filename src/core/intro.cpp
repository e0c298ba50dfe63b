#include "core/intro.h"
#include "config.h"
#include "animation/story.h"
#include "content/content.h"
#include "gl/gl_util.h"
#include "precompute/ibl.h"
#include "render/renderer.h"
#include "shaders.h" // generated from shaders/ at build time
#include <glm/gtc/matrix_transform.hpp>
#include <string.h>

namespace {

// Material scene: a 7 x 7 grid, roughness 0..1 across, metalness 0..1 down.
const int GRID = 7;
const int GRID_TEXTURE_SIZE = 4;

struct State {
    SceneId scene;
    Materials room_materials, grid_materials;
    GpuMesh room, robot, grid;
    glm::vec4 lights[CONTENT_LIGHT_COUNT]; // w = full intensity (end of the timeline)
    float probe_intensity[2];              // per light group (room, corridor): sum of w
    RenderTarget hdr;
    intro::Lighting lighting;
    intro::Stats stats;
};
State state;

// Counts for intro::stats(); the compo exe never reads them, so it does not keep them.
#if INTRO_STATS
#define STAT(statement) statement
#else
#define STAT(statement)
#endif

bool report(ProgressFn progress, void* user, int stage)
{
    return !progress || progress(stage, float(stage) / STAGE_COUNT, user);
}

GpuMesh upload(Mesh& mesh)
{
    GpuMesh gpu = gpu_mesh_upload(mesh);
    STAT(state.stats.meshes++);
    STAT(state.stats.triangles += mesh.index_count / 3);
    mesh_free(mesh);
    return gpu;
}

int light_group(int light) { return light < ROOM_LIGHT_COUNT ? 0 : 1; }

// A probe's view of the room: point lights only, those of one group (`user`) at full intensity.
void draw_probe_view(const glm::mat4& view_projection, glm::vec3 eye, void* user)
{
    int group = *(const int*)user;
    glm::vec4 lights[CONTENT_LIGHT_COUNT];
    for (int i = 0; i < CONTENT_LIGHT_COUNT; ++i)
        lights[i] = glm::vec4(glm::vec3(state.lights[i]),
                              light_group(i) == group ? state.lights[i].w : 0.f);
    SceneLighting lighting = {lights, CONTENT_LIGHT_COUNT, {0, 0}, {0, 0}, 0, {0, 0}, 0};
    render_scene_begin(view_projection, eye, state.room_materials, lighting);
    render_mesh(state.room, 0);
}

// Reports texture progress per layer: the textures are the longest CPU stage, and Escape must
// work during precalc (the platform's callback pumps the window's messages).
bool build_textures(ProgressFn progress, void* user)
{
    state.room_materials = materials_create(TEXTURE_SIZE, MATERIAL_COUNT);
    int bytes = TEXTURE_SIZE * TEXTURE_SIZE * 4;
    unsigned char* maps = new unsigned char[bytes * 3];
    for (int layer = 0; layer < MATERIAL_COUNT; ++layer) {
        content_generate_texture(layer, maps, maps + bytes, maps + 2 * bytes);
        materials_upload(state.room_materials, layer, maps, maps + bytes, maps + 2 * bytes);
        if (progress && !progress(STAGE_TEXTURES, float(layer + 1) / (MATERIAL_COUNT * STAGE_COUNT), user))
            return false;
    }
    delete[] maps;
    materials_finish(state.room_materials);
    STAT(state.stats.textures = MATERIAL_COUNT);
#if EXTRA_SCENES
    if (state.scene == SCENE_MATERIALS) {
        state.grid_materials = materials_create(GRID_TEXTURE_SIZE, GRID * GRID);
        for (int row = 0; row < GRID; ++row)
            for (int col = 0; col < GRID; ++col)
                materials_upload_constant(state.grid_materials, row * GRID + col,
                                          glm::vec3(0.9f, 0.25f, 0.2f), float(row) / (GRID - 1),
                                          float(col) / (GRID - 1));
        materials_finish(state.grid_materials);
        STAT(state.stats.textures += GRID * GRID);
    }
#endif
    return true;
}

void build_meshes()
{
    Mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    content_build_room(mesh);
    state.room = upload(mesh);
    content_build_robot(mesh);
    state.robot = upload(mesh);
#if EXTRA_SCENES
    if (state.scene == SCENE_MATERIALS) {
        for (int row = 0; row < GRID; ++row)
            for (int col = 0; col < GRID; ++col)
                mesh_add_sphere(mesh, glm::vec3((col - 3) * 1.2f, (3 - row) * 1.2f, -9.f), 0.5f, 24,
                                48, (unsigned char)(row * GRID + col));
        state.grid = upload(mesh);
    }
#endif
    glm::vec3 positions[CONTENT_LIGHT_COUNT];
    content_lights(positions);
    // Light state of the probes: each sees its own group's lights at their intensity at the end
    // of the timeline (all on) and no other light. At run time each probe's image based term is
    // scaled by its group's current total intensity over that one (light transport is linear).
    StoryFrame story;
    story_evaluate(story_duration(), story);
    state.probe_intensity[0] = state.probe_intensity[1] = 0;
    for (int i = 0; i < CONTENT_LIGHT_COUNT; ++i) {
        state.lights[i] = glm::vec4(positions[i], story.light_intensity[i]);
        state.probe_intensity[light_group(i)] += story.light_intensity[i];
    }
    STAT(state.stats.lights = CONTENT_LIGHT_COUNT);
    STAT(state.stats.joints = JOINT_COUNT);
    STAT(state.stats.keyframes = story_keyframe_count());
}

#if EXTRA_SCENES
// SCENE_ROBOT: the generators' output seen from fixed cameras, independent of the story.
void content_view(float time, StoryFrame& story)
{
    static const float cameras[3][6] = {
        // eye xyz, target xyz
        {0.f, 1.3f, 3.2f, 0.f, 1.0f, 0.f},     // front: the robot faces +z
        {3.0f, 1.2f, 0.4f, 0.f, 1.0f, 0.f},    // side
        {-2.2f, 0.9f, 1.0f, -3.9f, 0.15f, 1.6f}, // close-up: tread plate meeting the brick wall
    };
    const float* c = cameras[time < 1 ? 0 : time < 2 ? 1 : 2];
    story.eye = glm::vec3(c[0], c[1], c[2]);
    story.view = glm::lookAt(story.eye, glm::vec3(c[3], c[4], c[5]), glm::vec3(0, 1, 0));
    story.fov_y = 0.9f;
    for (int i = 0; i < CONTENT_LIGHT_COUNT; ++i) story.light_intensity[i] = state.lights[i].w;
    for (int j = 0; j < JOINT_COUNT; ++j) story.joints[j] = glm::mat4(1); // bind pose
}
#endif

}  // namespace

namespace intro {

bool init(SceneId scene, ProgressFn progress, void* user)
{
    state.scene = scene;
    if (!report(progress, user, STAGE_TEXTURES)) return false;
    if (!renderer_init() || !ibl_init()) return false;
    STAT(state.stats.shader_bytes = int(sizeof shader_scene_vert + sizeof shader_scene_frag +
                                        sizeof shader_post_vert + sizeof shader_post_frag +
                                        sizeof shader_irradiance_comp + sizeof shader_prefilter_comp +
                                        sizeof shader_brdf_lut_comp - 7));
    if (!build_textures(progress, user)) return false;
    if (!report(progress, user, STAGE_MESHES)) return false;
    build_meshes();
    if (!report(progress, user, STAGE_PROBE)) return false;
    Lighting& l = state.lighting;
    static const int groups[2] = {0, 1};
    l.probe = gl_cube_map(GL_RGBA16F, PROBE_SIZE, gl_mip_count(PROBE_SIZE));
    ibl_render_probe(l.probe, PROBE_SIZE, glm::vec3(PROBE_POINT), draw_probe_view, (void*)&groups[0]);
    l.corridor_probe = gl_cube_map(GL_RGBA16F, PROBE_SIZE, gl_mip_count(PROBE_SIZE));
    ibl_render_probe(l.corridor_probe, PROBE_SIZE, glm::vec3(CORRIDOR_PROBE_POINT), draw_probe_view,
                     (void*)&groups[1]);
    if (!report(progress, user, STAGE_IRRADIANCE)) return false;
    l.irradiance = ibl_irradiance(l.probe, PROBE_SIZE);
    l.corridor_irradiance = ibl_irradiance(l.corridor_probe, PROBE_SIZE);
    if (!report(progress, user, STAGE_PREFILTER)) return false;
    l.prefiltered = ibl_prefilter(l.probe, PROBE_SIZE);
    l.corridor_prefiltered = ibl_prefilter(l.corridor_probe, PROBE_SIZE);
    if (!report(progress, user, STAGE_BRDF_LUT)) return false;
    l.brdf_lut = ibl_brdf_lut();
    return report(progress, user, STAGE_COUNT);
}

float duration() { return story_duration(); }

const Stats& stats() { return state.stats; }

const Lighting& lighting() { return state.lighting; }

Viewport letterbox(const Viewport& outer)
{
    Viewport box = outer;
    if (outer.width * ASPECT_H > outer.height * ASPECT_W) {
        box.width = outer.height * ASPECT_W / ASPECT_H;
        box.x += (outer.width - box.width) / 2;
    } else {
        box.height = outer.width * ASPECT_H / ASPECT_W;
        box.y += (outer.height - box.height) / 2;
    }
    return box;
}

void draw_loading_bar(float fraction, const Viewport& viewport)
{
    Viewport box = letterbox(viewport);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Enable(GL_SCISSOR_TEST);
    int w = box.width * 6 / 10, h = box.height / 60 + 2;
    int x = box.x + (box.width - w) / 2, y = box.y + box.height / 2 - h / 2;
    gl.Scissor(x - 2, y - 2, w + 4, h + 4);
    gl.ClearColor(0.35f, 0.37f, 0.4f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Scissor(x, y, int(w * fraction), h);
    gl.ClearColor(0.9f, 0.55f, 0.15f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
}

void frame(float time, const Viewport& viewport)
{
    if (viewport.width <= 0 || viewport.height <= 0) return; // minimised window
    int target = 0;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    Viewport box = letterbox(viewport);
    if (state.hdr.width != box.width || state.hdr.height != box.height) {
        if (state.hdr.framebuffer) gl_render_target_free(state.hdr);
        state.hdr = gl_render_target(GL_RGBA16F, box.width, box.height, true);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, state.hdr.framebuffer);
    gl.Viewport(0, 0, box.width, box.height);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_CULL_FACE);
    float aspect = float(box.width) / box.height;
    const Lighting& l = state.lighting;

#if EXTRA_SCENES
    if (state.scene == SCENE_MATERIALS) {
        glm::mat4 projection = glm::perspective(0.95f, aspect, 0.1f, 100.f);
        render_sky(l.probe, projection); // camera at the origin looking down -z
        const glm::vec4 lights[2] = {glm::vec4(-4, 4, -4, 30), glm::vec4(4, 4, -4, 30)};
        SceneLighting lighting = {lights, 2, {l.irradiance, 0}, {l.prefiltered, 0}, l.brdf_lut,
                                  {1, 0}, 1e9f};
        render_scene_begin(projection, glm::vec3(0), state.grid_materials, lighting);
        render_mesh(state.grid, 0);
    } else
#endif
    {
        StoryFrame story;
        story_evaluate(time, story);
#if EXTRA_SCENES
        if (state.scene == SCENE_ROBOT) content_view(time, story);
#endif
        glm::mat4 view_projection = glm::perspective(story.fov_y, aspect, 0.05f, 100.f) * story.view;
        glm::vec4 lights[CONTENT_LIGHT_COUNT];
        float on[2] = {0, 0};
        for (int i = 0; i < CONTENT_LIGHT_COUNT; ++i) {
            lights[i] = glm::vec4(glm::vec3(state.lights[i]), story.light_intensity[i]);
            on[light_group(i)] += story.light_intensity[i];
        }
        SceneLighting lighting = {lights, CONTENT_LIGHT_COUNT,
                                  {l.irradiance, l.corridor_irradiance},
                                  {l.prefiltered, l.corridor_prefiltered}, l.brdf_lut, {0, 0},
                                  PROBE_SPLIT_Z};
        for (int g = 0; g < 2; ++g)
            if (state.probe_intensity[g] > 0) lighting.ibl[g] = on[g] / state.probe_intensity[g];
        render_scene_begin(view_projection, story.eye, state.room_materials, lighting);
        render_mesh(state.room, 0);
        render_mesh(state.robot, story.joints);
    }
    gl.Disable(GL_CULL_FACE);

    // Post: tone map into the caller's framebuffer, black bars around the 16:9 box.
    gl.BindFramebuffer(GL_FRAMEBUFFER, target);
    gl.Viewport(viewport.x, viewport.y, viewport.width, viewport.height);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Viewport(box.x, box.y, box.width, box.height);
    render_post(state.hdr.color, EXPOSURE);
}

}  // namespace intro
