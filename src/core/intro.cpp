#include "core/intro.h"
#include "config.h"
#include "animation/story.h"
#include "content/mesh.h"
#include "gl/gl_util.h"
#include "render/gpu_mesh.h"
#include "shaders.h" // generated from shaders/ at build time
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string.h>

namespace {

const int ROOM_LIGHTS = 2;
const int CORRIDOR_LIGHTS = 8;
const int LIGHT_COUNT = ROOM_LIGHTS + CORRIDOR_LIGHTS;

enum Material { MAT_FLOOR, MAT_WALL, MAT_CEILING, MAT_PROP, MATERIAL_COUNT };

struct State {
    SceneId scene;
    unsigned scene_program, post_program;
    GpuMesh room;
    unsigned empty_vertex_array; // core profile draws need a VAO, even with no attributes
    RenderTarget hdr;
    glm::vec4 lights[LIGHT_COUNT];
    intro::Stats stats;
};
State state;

// The room (8 x 3.5 x 8 m around the origin) opening at +z into a corridor 2.5 m wide.
void build_room(Mesh& mesh)
{
    const float W = 4, H = 3.5f, D = 4, CW = 1.25f, CH = 3, CL = 40;
    const float UV = 2; // metres per texture repeat
    mesh_add_quad(mesh, {-W, 0, -D}, {0, 0, 2 * D}, {2 * W, 0, 0}, UV, MAT_FLOOR);
    mesh_add_quad(mesh, {-W, H, -D}, {2 * W, 0, 0}, {0, 0, 2 * D}, UV, MAT_CEILING);
    mesh_add_quad(mesh, {-W, 0, -D}, {2 * W, 0, 0}, {0, H, 0}, UV, MAT_WALL);      // back
    mesh_add_quad(mesh, {-W, 0, D}, {0, 0, -2 * D}, {0, H, 0}, UV, MAT_WALL);      // left
    mesh_add_quad(mesh, {W, 0, -D}, {0, 0, 2 * D}, {0, H, 0}, UV, MAT_WALL);       // right
    mesh_add_quad(mesh, {W, 0, D}, {CW - W, 0, 0}, {0, H, 0}, UV, MAT_WALL);       // front, right of the opening
    mesh_add_quad(mesh, {-CW, 0, D}, {CW - W, 0, 0}, {0, H, 0}, UV, MAT_WALL);     // front, left
    mesh_add_quad(mesh, {CW, CH, D}, {-2 * CW, 0, 0}, {0, H - CH, 0}, UV, MAT_WALL); // lintel
    // The corridor: floor, ceiling, two walls, the far end.
    mesh_add_quad(mesh, {-CW, 0, D}, {0, 0, CL}, {2 * CW, 0, 0}, UV, MAT_FLOOR);
    mesh_add_quad(mesh, {-CW, CH, D}, {2 * CW, 0, 0}, {0, 0, CL}, UV, MAT_CEILING);
    mesh_add_quad(mesh, {-CW, 0, D + CL}, {0, 0, -CL}, {0, CH, 0}, UV, MAT_WALL);
    mesh_add_quad(mesh, {CW, 0, D}, {0, 0, CL}, {0, CH, 0}, UV, MAT_WALL);
    mesh_add_quad(mesh, {CW, 0, D + CL}, {-2 * CW, 0, 0}, {0, CH, 0}, UV, MAT_WALL);
    // A few crates in the room.
    mesh_add_box(mesh, {-3.2f, 0, -3.2f}, {-2.2f, 1, -2.2f}, false, 1, MAT_PROP);
    mesh_add_box(mesh, {2.1f, 0, -3.4f}, {3.3f, 0.8f, -2.4f}, false, 1, MAT_PROP);
    mesh_add_box(mesh, {-0.5f, 0, -0.5f}, {0.5f, 1.8f, 0.5f}, false, 1, MAT_PROP); // stands in for the robot

    for (int i = 0; i < LIGHT_COUNT; ++i)
        state.lights[i] = i < ROOM_LIGHTS
                              ? glm::vec4(i ? 2.5f : -2.5f, 3.f, 0, 0)
                              : glm::vec4(0, 2.7f, D + 2.5f + 5.f * (i - ROOM_LIGHTS), 0);
}

bool report(ProgressFn progress, void* user, int stage)
{
    return !progress || progress(stage, float(stage) / STAGE_COUNT, user);
}

}  // namespace

namespace intro {

bool init(SceneId scene, ProgressFn progress, void* user)
{
    state.scene = scene;
    if (!report(progress, user, STAGE_TEXTURES)) return false;
    if (!report(progress, user, STAGE_MESHES)) return false;
    Mesh room;
    memset(&room, 0, sizeof room);
    build_room(room);
    state.room = gpu_mesh_upload(room);
    state.stats.meshes = 1;
    state.stats.triangles = room.index_count / 3;
    state.stats.lights = LIGHT_COUNT;
    state.stats.joints = JOINT_COUNT;
    state.stats.shader_bytes = int(sizeof shader_scene_vert + sizeof shader_scene_frag +
                                   sizeof shader_post_vert + sizeof shader_post_frag - 4);
    mesh_free(room);
    state.scene_program = gl_program(shader_scene_vert, shader_scene_frag);
    state.post_program = gl_program(shader_post_vert, shader_post_frag);
    gl.CreateVertexArrays(1, &state.empty_vertex_array);
    if (!state.scene_program || !state.post_program) return false;
    for (int stage = STAGE_PROBE; stage <= STAGE_COUNT; ++stage)
        if (!report(progress, user, stage)) return false;
    return true;
}

float duration() { return story_duration(); }

const Stats& stats() { return state.stats; }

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

    StoryFrame story;
    story_evaluate(time, story);
    glm::mat4 projection =
        glm::perspective(story.fov_y, float(box.width) / box.height, 0.05f, 100.f);
    glm::mat4 view_projection = projection * story.view;

    gl.BindFramebuffer(GL_FRAMEBUFFER, state.hdr.framebuffer);
    gl.Viewport(0, 0, box.width, box.height);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.Enable(GL_CULL_FACE);
    gl.UseProgram(state.scene_program);
    gl.UniformMatrix4fv(0, 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.Uniform1i(1, 0);
    gl.Uniform3fv(2, 1, glm::value_ptr(story.eye));
    glm::vec4 lights[LIGHT_COUNT];
    for (int i = 0; i < LIGHT_COUNT; ++i)
        lights[i] = glm::vec4(glm::vec3(state.lights[i]), story.light_intensity[i]);
    gl.Uniform1i(3, LIGHT_COUNT);
    gl.Uniform4fv(40, LIGHT_COUNT, glm::value_ptr(lights[0]));
    static const float materials[MATERIAL_COUNT][4] = {
        {0.55f, 0.56f, 0.58f, 0.35f}, // floor
        {0.60f, 0.28f, 0.18f, 0.85f}, // wall
        {0.45f, 0.46f, 0.48f, 0.5f},  // ceiling
        {0.25f, 0.40f, 0.60f, 0.4f},  // props
    };
    gl.Uniform4fv(60, MATERIAL_COUNT, materials[0]);
    gpu_mesh_draw(state.room);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);

    // Post: tone map into the caller's framebuffer, black bars around the 16:9 box.
    gl.BindFramebuffer(GL_FRAMEBUFFER, target);
    gl.Viewport(viewport.x, viewport.y, viewport.width, viewport.height);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Viewport(box.x, box.y, box.width, box.height);
    gl.UseProgram(state.post_program);
    gl.BindTextureUnit(0, state.hdr.color);
    gl.Uniform1f(0, 1.f);
    gl.BindVertexArray(state.empty_vertex_array);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace intro
