#include "render/scene_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "layout.glsl"
#include "render/shadow_pass.h"
#include "shaders.h" // generated from shaders/ at build time
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

static unsigned scene_program;

bool scene_pass_init()
{
    scene_program = gl_program(shader_scene_vert, shader_scene_frag);
    return scene_program != 0;
}

void render_scene_begin(const glm::mat4& view_projection, glm::vec3 eye, const Materials& materials,
                        const SceneLighting& lighting)
{
    static_assert(U_SCENE_JOINTS + LAYOUT_JOINT_COUNT <= U_SCENE_LIGHTS ||
                      U_SCENE_LIGHTS + LIGHT_MAX <= U_SCENE_JOINTS,
                  "u_joints and u_lights overlap: move one in shaders/layout.glsl");
    static_assert(U_SCENE_PROBE_SPLIT < U_SCENE_JOINTS, "uniforms overlap u_joints");
    static_assert(U_SCENE_LIGHTS + LIGHT_MAX <= U_SCENE_LIGHT_SHADOW &&
                      U_SCENE_LIGHT_SHADOW + LIGHT_MAX <= U_SCENE_EMISSION &&
                      U_SCENE_EMISSION + LIGHT_MAX <= U_SCENE_VISOR &&
                      U_SCENE_SPHERE_COUNT < U_SCENE_SPHERES,
                  "the look's uniform arrays overlap: move one in shaders/layout.glsl");
    gl.Enable(GL_DEPTH_TEST);
    gl.UseProgram(scene_program);
    gl.UniformMatrix4fv(U_SCENE_VIEW_PROJECTION, 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.Uniform3fv(U_SCENE_EYE, 1, glm::value_ptr(eye));
    gl.Uniform1i(U_SCENE_LIGHT_COUNT, lighting.light_count);
    gl.Uniform2f(U_SCENE_IBL, lighting.ibl[0], lighting.ibl[1]);
    gl.Uniform1f(U_SCENE_PREFILTER_LOD, float(PREFILTER_LEVELS - 1));
    gl.Uniform1f(U_SCENE_PROBE_SPLIT, lighting.probe_split);
    gl.Uniform1f(U_SCENE_LAMP_LAYER, materials.lamp_layer < 0 ? 1e6f : float(materials.lamp_layer));
    // (zero, as callers without the look leave it: no limit)
    gl.Uniform1f(U_SCENE_LIGHT_RANGE, lighting.light_range > 0 ? lighting.light_range : 1e9f);
    // The room's probe where some pixel lies before the blend's end, the corridor's where some
    // lies past its start.
    gl.Uniform2f(U_SCENE_PROBES, lighting.lo.z < lighting.probe_split + 0.5f ? 0.f : 1.f,
                 lighting.hi.z > lighting.probe_split - 0.5f ? 2.f : 1.f);
    if (lighting.light_count)
        gl.Uniform4fv(U_SCENE_LIGHTS, lighting.light_count, glm::value_ptr(lighting.lights[0]));
    // The look's arrays go up whole every time: a caller that has none leaves zeros, not the
    // previous caller's values.
    gl.Uniform1fv(U_SCENE_LIGHT_SHADOW, LIGHT_MAX, lighting.light_shadow);
    gl.Uniform1fv(U_SCENE_EMISSION, LIGHT_MAX, lighting.emission);
    gl.Uniform1f(U_SCENE_VISOR, lighting.visor);
    gl.Uniform3fv(U_SCENE_OCCLUSION_MIN, 1, glm::value_ptr(lighting.occlusion_min));
    gl.Uniform3fv(U_SCENE_OCCLUSION_SCALE, 1, glm::value_ptr(lighting.occlusion_scale));
    gl.Uniform1i(U_SCENE_SPHERE_COUNT, lighting.sphere_count);
    gl.Uniform4fv(U_SCENE_SPHERES, AO_SPHERES_MAX, glm::value_ptr(lighting.spheres[0]));
    // Indexed by texture unit (TEX_*).
    static_assert(TEX_ALBEDO == 0 && TEX_NORMAL == 1 && TEX_IRRADIANCE == 2 &&
                      TEX_PREFILTERED == 3 && TEX_BRDF_LUT == 4 && TEX_CORRIDOR_IRRADIANCE == 5 &&
                      TEX_CORRIDOR_PREFILTERED == 6 && TEX_SHADOW == 7 && TEX_OCCLUSION == 8 &&
                      TEX_SCENE_COUNT == 9,
                  "textures[] below is in texture unit order");
    const unsigned textures[TEX_SCENE_COUNT] = {
        materials.albedo,        materials.normal,      lighting.irradiance[0],
        lighting.prefiltered[0], lighting.brdf_lut,     lighting.irradiance[1],
        lighting.prefiltered[1], lighting.shadow_cubes, lighting.occlusion};
    for (int i = 0; i < TEX_SCENE_COUNT; ++i) gl.BindTextureUnit(i, textures[i]);
}

void render_mesh(const GpuMesh& mesh, const glm::mat4* joints)
{
    gl.Uniform1i(U_SCENE_SKINNED, joints != 0);
    if (joints)
        gl.UniformMatrix4fv(U_SCENE_JOINTS, JOINT_COUNT, GL_FALSE, glm::value_ptr(joints[0]));
    gpu_mesh_draw(mesh);
}

void render_mesh_slice(const GpuMesh& mesh, int slice)
{
    gl.Uniform1i(U_SCENE_SKINNED, 0);
    gpu_mesh_draw_slice(mesh, slice);
}

int scene_robot_spheres(const glm::mat4* joints, glm::vec4* spheres)
{
    // Bind-pose centres (cm) of the left leg and of the trunk, each carried by its joint's
    // skinning matrix; the leg's are mirrored to the right. The feet get two each (heel, toe):
    // the contact darkening where they stand is what reads most.
    struct Ball {
        unsigned char joint, y;
        signed char x, z, radius;
    };
    // clang-format off
    static const Ball balls[] = {
        // joint    y   x   z  radius
        {J_ANKLE_L, 6, 12, 0, 7},  {J_ANKLE_L, 5, 12, 13, 7}, {J_KNEE_L, 45, 12, 0, 9},
        {J_ROOT, 97, 0, 0, 17},    {J_CHEST, 145, 0, 0, 22},  {J_HEAD, 190, 0, 0, 14},
    };
    // clang-format on
    int n = 0;
    for (const Ball& b : balls)
        for (int side = 0; side < (b.joint >= J_HIP_L ? 2 : 1); ++side) {
            glm::vec4 bind(side ? -b.x : b.x, b.y, b.z, 100);
            glm::vec4 world = joints[rig_side(b.joint, side)] * (bind * 0.01f);
            spheres[n++] = glm::vec4(glm::vec3(world), b.radius * 0.01f);
        }
    return n;
}

// Compacts into `lighting` the lights that are on and reach the box lo..hi (within
// lighting.light_range of it): lights that are off or too far cost the program nothing.
// The SHADOW_SOFT_LIGHTS nearest of them (to the box's centre) get the soft four-tap shadow,
// the others one tap (the fraction .5 of light_shadow marks the soft ones).
static void pick_lights(const FrameInputs& frame, const FrameTargets& targets, glm::vec3 lo,
                        glm::vec3 hi, SceneLighting& lighting, glm::vec4* on)
{
    lighting.lo = lo, lighting.hi = hi;
    int n = 0;
    float far[LIGHT_MAX];
    for (int i = 0; i < frame.light_count; ++i) {
        glm::vec3 at(frame.lights[i]);
        if (frame.lights[i].w <= 0 ||
            glm::distance(glm::clamp(at, lo, hi), at) >= lighting.light_range)
            continue;
        far[n] = glm::distance(at, (lo + hi) * 0.5f);
        lighting.light_shadow[n] = targets.light_shadow[i];
        on[n++] = frame.lights[i];
    }
    for (int i = 0; i < n; ++i) {
        int nearer = 0;
        for (int j = 0; j < n; ++j) nearer += far[j] < far[i] || (far[j] == far[i] && j < i);
        if (nearer < SHADOW_SOFT_LIGHTS && lighting.light_shadow[i] > 0)
            lighting.light_shadow[i] += 0.5f;
    }
    lighting.light_count = n;
    lighting.lights = on;
}

void scene_pass(const World& world, const FrameInputs& frame, FrameTargets& targets)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, targets.hdr.framebuffer);
    gl.Viewport(0, 0, targets.box.width, targets.box.height);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_CULL_FACE);
    float aspect = float(targets.box.width) / targets.box.height;
    glm::mat4 view_projection =
        glm::perspective(frame.fov_y, aspect, frame.near_plane, frame.far_plane) * frame.view;
    if (world.background) world.background(world, view_projection);
    const IblMaps& ibl = world.ibl;
    SceneLighting lighting = {0,
                              0,
                              {ibl.irradiance[0], ibl.irradiance[1]},
                              {ibl.prefiltered[0], ibl.prefiltered[1]},
                              ibl.brdf_lut,
                              {frame.ibl[0], frame.ibl[1]},
                              frame.probe_split};
    // The lamps glow with their lights (the table's lights, as scene_set_lights places them).
    const Light* table = light_table();
    for (int i = 0; i < LIGHT_COUNT && i < frame.light_count; ++i)
        lighting.emission[i] = light_emission(table[i], frame.lights[i].w);
    lighting.visor = frame.visor_glow * VISOR_EMISSION;
    lighting.shadow_cubes = world.shadow_cubes;
    lighting.light_range = world.light_range > 0 ? world.light_range : 1e9f;
    glm::vec4 robot = shadow_robot_bounds(frame.joints);
    int spheres = 0;
#if LOOK_AO
    // (the edit mode's switch off: neither the volume nor the spheres darken anything)
    bool ao = !(frame.passes_off & PASS_OFF_AO);
    if (ao && (lighting.occlusion = world.occlusion)) {
        lighting.occlusion_min = world.occlusion_min;
        lighting.occlusion_scale = 1.f / (world.occlusion_max - world.occlusion_min);
    }
    // The robot darkens what it stands on and near: spheres for the static drawables.
    for (int i = 0; i < world.drawable_count; ++i)
        if (ao && world.drawables[i].skinned)
            spheres = scene_robot_spheres(frame.joints, lighting.spheres);
#endif
    glm::vec4 on[LIGHT_MAX];
    static_assert(MESH_SLICES_MAX <= 32, "done[] holds a bit per slice");
    unsigned done[WORLD_DRAWABLES_MAX] = {}; // slices drawn, a bit each
    // Nearest first, so that the depth test spares the shading of what lies behind: the robot
    // (skinned drawables: lit as one piece, by the lights that reach its bounding sphere), then
    // the static drawables' slices by their distance from the eye.
    for (int i = 0; i < world.drawable_count; ++i) {
        const Drawable& d = world.drawables[i];
        if (!d.skinned) continue;
        pick_lights(frame, targets, glm::vec3(robot) - robot.w, glm::vec3(robot) + robot.w,
                    lighting, on);
        lighting.sphere_count = 0;
        render_scene_begin(view_projection, frame.eye, *world.materials, lighting);
        render_mesh(d.mesh, frame.joints);
    }
    for (;;) {
        const Drawable* nearest = 0;
        int slice = 0;
        float best = 1e30f;
        for (int i = 0; i < world.drawable_count; ++i)
            for (int k = 0; k < world.drawables[i].mesh.slice_count; ++k) {
                const MeshSlice& s = world.drawables[i].mesh.slices[k];
                float far = glm::distance(glm::clamp(frame.eye, s.lo, s.hi), frame.eye);
                bool drawn = done[i] >> k & 1;
                if (!world.drawables[i].skinned && !drawn && far < best)
                    best = far, nearest = &world.drawables[i], slice = k;
            }
        if (!nearest) break;
        done[nearest - world.drawables] |= 1 << slice;
        const MeshSlice& s = nearest->mesh.slices[slice];
        pick_lights(frame, targets, s.lo, s.hi, lighting, on);
        // (the spheres darken nothing beyond 1.6 m of the robot's centre: six radii)
        glm::vec3 c(robot);
        lighting.sphere_count = glm::distance(glm::clamp(c, s.lo, s.hi), c) < 1.6f ? spheres : 0;
        render_scene_begin(view_projection, frame.eye, *world.materials, lighting);
        render_mesh_slice(nearest->mesh, slice);
    }
    gl.Disable(GL_CULL_FACE);
}

void world_add(World& world, const GpuMesh& mesh, bool skinned)
{
    world.drawables[world.drawable_count++] = {mesh, skinned};
}
