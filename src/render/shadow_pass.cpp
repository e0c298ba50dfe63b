#include "render/shadow_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "render/cube_faces.h"
#include "render/scene_pass.h"
#include "layout.glsl"
#include "shaders.h"
#include <glm/gtc/type_ptr.hpp>
#include <math.h>

#if LOOK_SHADOWS
static unsigned shadow_program, shadow_framebuffer;

bool shadow_pass_init()
{
    shadow_program = gl_program(shader_scene_vert, shader_shadow_frag);
    gl.CreateFramebuffers(1, &shadow_framebuffer);
    return shadow_program != 0;
}

// Draws the world's drawables that are (skinned) or are not (!skinned) into face `face` of
// cube `cube`, seen from `light`; `clear` clears the face first.
static void draw_face(const World& world, const glm::mat4* joints, int cube, int face,
                      glm::vec3 light, bool clear)
{
    gl.NamedFramebufferTextureLayer(shadow_framebuffer, GL_DEPTH_ATTACHMENT, world.shadow_cubes, 0,
                                    cube * CUBE_FACE_COUNT + face);
    if (clear) gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UniformMatrix4fv(
        U_SCENE_VIEW_PROJECTION, 1, GL_FALSE,
        glm::value_ptr(cube_face_view_projection(face, light, SHADOW_NEAR, SHADOW_FAR)));
    gl.Uniform3fv(U_SHADOW_LIGHT, 1, glm::value_ptr(light));
    float reach = world.light_range > 0 ? world.light_range : 1e30f;
    for (int i = 0; i < world.drawable_count; ++i) {
        const Drawable& d = world.drawables[i];
        if (d.skinned != (joints != 0)) continue;
        if (joints) {
            render_mesh(d.mesh, joints);
            continue;
        }
        // Static slices the light reaches and the face sees: nothing beyond its reach can cast
        // onto what the light lights.
        for (int k = 0; k < d.mesh.slice_count; ++k) {
            const MeshSlice& s = d.mesh.slices[k];
            glm::vec3 centre = (s.lo + s.hi) * 0.5f - light;
            if (glm::distance(glm::clamp(light, s.lo, s.hi), light) < reach &&
                shadow_face_sees(face, centre, glm::length(s.hi - s.lo) * 0.5f))
                render_mesh_slice(d.mesh, k);
        }
    }
}

static void begin()
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
    gl.Viewport(0, 0, SHADOW_SIZE, SHADOW_SIZE);
    gl.Enable(GL_DEPTH_TEST);
    // Half of the faces flip handedness, and both sides of a surface cast: no culling.
    gl.Disable(GL_CULL_FACE);
    gl.UseProgram(shadow_program);
}

void shadow_bake(World& world)
{
    int count = world.shadow_light_count;
    if (!count) return;
    unsigned cubes;
    gl.CreateTextures(GL_TEXTURE_CUBE_MAP_ARRAY, 1, &cubes);
    gl.TextureStorage3D(cubes, 1, GL_DEPTH_COMPONENT32F, SHADOW_SIZE, SHADOW_SIZE,
                        (count + SHADOW_CASTERS) * CUBE_FACE_COUNT);
    // Hardware comparison with bilinear filtering: every lookup is a 2x2 PCF.
    gl.TextureParameteri(cubes, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TextureParameteri(cubes, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TextureParameteri(cubes, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TextureParameteri(cubes, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    world.shadow_cubes = cubes;
    begin();
    for (int light = 0; light < count; ++light)
        for (int face = 0; face < CUBE_FACE_COUNT; ++face)
            draw_face(world, 0, light, face, world.shadow_lights[light], true);
}

void shadow_pass(const World& world, const FrameInputs& frame, FrameTargets& targets)
{
    int count = world.shadow_light_count;
    // (the edit mode's switch off: no light is shadowed, and no cube is redrawn)
    if (frame.passes_off & PASS_OFF_SHADOWS) count = 0;
    for (int i = 0; i < LIGHT_MAX; ++i) targets.light_shadow[i] = i < count ? i + 1.f : 0.f;
    bool robot = false;
    for (int i = 0; i < world.drawable_count; ++i) robot |= world.drawables[i].skinned;
    if (!count || !robot) return;
    glm::vec4 bounds = shadow_robot_bounds(frame.joints);
    int picked[SHADOW_CASTERS];
    int casters = shadow_pick_casters(frame.lights, count, glm::vec3(bounds), picked);
    begin();
    for (int k = 0; k < casters; ++k) {
        int light = picked[k], cube = count + k;
        gl.CopyImageSubData(world.shadow_cubes, GL_TEXTURE_CUBE_MAP_ARRAY, 0, 0, 0,
                            light * CUBE_FACE_COUNT, world.shadow_cubes, GL_TEXTURE_CUBE_MAP_ARRAY,
                            0, 0, 0, cube * CUBE_FACE_COUNT, SHADOW_SIZE, SHADOW_SIZE,
                            CUBE_FACE_COUNT);
        glm::vec3 at = world.shadow_lights[light];
        for (int face = 0; face < CUBE_FACE_COUNT; ++face)
            if (shadow_face_sees(face, glm::vec3(bounds) - at, bounds.w))
                draw_face(world, frame.joints, cube, face, at, false);
        targets.light_shadow[light] = cube + 1.f;
    }
}
#else
bool shadow_pass_init() { return true; }
void shadow_bake(World&) {}
void shadow_pass(const World&, const FrameInputs&, FrameTargets& targets)
{
    for (float& s : targets.light_shadow) s = 0;
}
#endif

glm::vec4 shadow_robot_bounds(const glm::mat4* joints)
{
    // The pelvis (bind position 1 m up) carried by its skinning matrix; arms stretched out and
    // the head stay within 1.2 m of it.
    return glm::vec4(glm::vec3(joints[J_ROOT] * glm::vec4(0, 1, 0, 1)), 1.2f);
}

int shadow_pick_casters(const glm::vec4* lights, int count, glm::vec3 robot, int* picked)
{
    float score[SHADOW_CASTERS];
    int n = 0;
    for (int i = 0; i < count; ++i) {
        glm::vec3 d = glm::vec3(lights[i]) - robot;
        float s = lights[i].w / (glm::dot(d, d) + 1e-4f);
        if (!(s > 0)) continue;
        // Insertion into the short list, best first.
        int at = n < SHADOW_CASTERS ? n++ : SHADOW_CASTERS;
        while (at > 0 && score[at - 1] < s) {
            if (at < SHADOW_CASTERS) score[at] = score[at - 1], picked[at] = picked[at - 1];
            --at;
        }
        if (at < SHADOW_CASTERS) score[at] = s, picked[at] = i;
    }
    return n;
}

bool shadow_face_sees(int face, glm::vec3 c, float radius)
{
    // Face f looks down axis f / 2 (sign by f's parity); its frustum is the four planes
    // axis >= |other| for the two other axes. A plane (a - u) / sqrt 2 >= 0 is missed when the
    // centre lies farther than the radius outside it.
    int axis = face >> 1;
    float along = face & 1 ? -c[axis] : c[axis];
    float reach = radius * 1.41421356f;
    return along + reach >= fabsf(c[(axis + 1) % 3]) && along + reach >= fabsf(c[(axis + 2) % 3]);
}
