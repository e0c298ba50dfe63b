#include "render/scene_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "layout.glsl"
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
    gl.Enable(GL_DEPTH_TEST);
    gl.UseProgram(scene_program);
    gl.UniformMatrix4fv(U_SCENE_VIEW_PROJECTION, 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.Uniform3fv(U_SCENE_EYE, 1, glm::value_ptr(eye));
    gl.Uniform1i(U_SCENE_LIGHT_COUNT, lighting.light_count);
    gl.Uniform2f(U_SCENE_IBL, lighting.ibl[0], lighting.ibl[1]);
    gl.Uniform1f(U_SCENE_PREFILTER_LOD, float(PREFILTER_LEVELS - 1));
    gl.Uniform1f(U_SCENE_PROBE_SPLIT, lighting.probe_split);
    if (lighting.light_count)
        gl.Uniform4fv(U_SCENE_LIGHTS, lighting.light_count, glm::value_ptr(lighting.lights[0]));
    // Indexed by texture unit (TEX_*).
    static_assert(TEX_ALBEDO == 0 && TEX_SURFACE == 1 && TEX_NORMAL == 2 && TEX_IRRADIANCE == 3 &&
                      TEX_PREFILTERED == 4 && TEX_BRDF_LUT == 5 && TEX_CORRIDOR_IRRADIANCE == 6 &&
                      TEX_CORRIDOR_PREFILTERED == 7 && TEX_SCENE_COUNT == 8,
                  "textures[] below is in texture unit order");
    const unsigned textures[TEX_SCENE_COUNT] = {materials.albedo,        materials.surface,
                                                materials.normal,        lighting.irradiance[0],
                                                lighting.prefiltered[0], lighting.brdf_lut,
                                                lighting.irradiance[1],  lighting.prefiltered[1]};
    for (int i = 0; i < TEX_SCENE_COUNT; ++i) gl.BindTextureUnit(i, textures[i]);
}

void render_mesh(const GpuMesh& mesh, const glm::mat4* joints)
{
    gl.Uniform1i(U_SCENE_SKINNED, joints != 0);
    if (joints)
        gl.UniformMatrix4fv(U_SCENE_JOINTS, JOINT_COUNT, GL_FALSE, glm::value_ptr(joints[0]));
    gpu_mesh_draw(mesh);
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
    SceneLighting lighting = {frame.lights,
                              frame.light_count,
                              {ibl.irradiance[0], ibl.irradiance[1]},
                              {ibl.prefiltered[0], ibl.prefiltered[1]},
                              ibl.brdf_lut,
                              {frame.ibl[0], frame.ibl[1]},
                              frame.probe_split};
    render_scene_begin(view_projection, frame.eye, *world.materials, lighting);
    for (int i = 0; i < world.drawable_count; ++i)
        render_mesh(world.drawables[i].mesh, world.drawables[i].skinned ? frame.joints : 0);
    gl.Disable(GL_CULL_FACE);
}

void world_add(World& world, const GpuMesh& mesh, bool skinned)
{
    world.drawables[world.drawable_count++] = {mesh, skinned};
}
