// The C++ <-> GLSL layout (shaders/layout.glsl): each linked program's interface, read back
// from GL (program interface queries), must sit exactly where the layout says, and every active
// resource must be one the layout names. A location or binding changed by hand in a shader, or
// a new uniform without a layout entry, fails here.
#include "gl/gl_util.h"
#include "gl_context.h"
#include "layout.glsl"
#include "shaders.h"
#include <EGL/egl.h>
#include <gtest/gtest.h>
#include <map>
#include <string>

namespace {

struct Query {
    PFNGLGETPROGRAMINTERFACEIVPROC GetProgramInterfaceiv;
    PFNGLGETPROGRAMRESOURCEIVPROC GetProgramResourceiv;
    PFNGLGETPROGRAMRESOURCENAMEPROC GetProgramResourceName;
    PFNGLGETUNIFORMIVPROC GetUniformiv;
};

bool load(Query& q)
{
#define GET(name) q.name = (decltype(q.name))eglGetProcAddress("gl" #name)
    GET(GetProgramInterfaceiv);
    GET(GetProgramResourceiv);
    GET(GetProgramResourceName);
    GET(GetUniformiv);
#undef GET
    return q.GetProgramInterfaceiv && q.GetProgramResourceiv && q.GetProgramResourceName &&
           q.GetUniformiv;
}

// name -> location (uniforms, inputs, outputs) or texture/image unit (samplers, images).
typedef std::map<std::string, int> Expected;

// Every active resource of `interface` in `program`: its location (for samplers and images the
// unit their uniform holds) must be the expected one, and every expected name must be active.
void check_interface(const Query& q, unsigned program, GLenum interface, const Expected& expected,
                     const char* what)
{
    int count = 0;
    q.GetProgramInterfaceiv(program, interface, GL_ACTIVE_RESOURCES, &count);
    std::map<std::string, bool> seen;
    for (int i = 0; i < count; ++i) {
        char name[128] = "";
        q.GetProgramResourceName(program, interface, i, sizeof name, 0, name);
        std::string n = name;
        if (n.rfind("gl_", 0) == 0) continue; // built-ins (gl_VertexID, gl_GlobalInvocationID)
        const GLenum properties[2] = {GL_LOCATION, GL_TYPE};
        int values[2] = {-1, 0};
        q.GetProgramResourceiv(program, interface, i, 2, properties, 2, 0, values);
        int got = values[0];
        GLenum type = GLenum(values[1]);
        bool unit = interface == GL_UNIFORM &&
                    (type == GL_SAMPLER_2D || type == GL_SAMPLER_2D_ARRAY ||
                     type == GL_SAMPLER_CUBE || type == GL_IMAGE_2D || type == GL_IMAGE_CUBE ||
                     type == GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW || type == GL_SAMPLER_3D ||
                     type == GL_IMAGE_3D);
        if (unit) q.GetUniformiv(program, values[0], &got);
        auto e = expected.find(n);
        ASSERT_NE(e, expected.end())
            << what << ": active " << n << " is not in shaders/layout.glsl";
        EXPECT_EQ(got, e->second) << what << ": " << n << (unit ? " unit" : " location");
        seen[n] = true;
    }
    for (const auto& e : expected)
        EXPECT_TRUE(seen.count(e.first)) << what << ": " << e.first << " is not active";
}

unsigned linked(unsigned program)
{
    EXPECT_NE(program, 0u) << "compile or link failed (the log is on stderr)";
    return program;
}

class Layout : public ::testing::Test {
protected:
    Query q = {};
    void SetUp() override
    {
        ASSERT_TRUE(test_gl_context());
        ASSERT_TRUE(load(q));
    }
};

} // namespace

TEST_F(Layout, SceneProgram)
{
    unsigned p = linked(gl_program(shader_scene_vert, shader_scene_frag));
    ASSERT_TRUE(p);
    check_interface(q, p, GL_PROGRAM_INPUT,
                    {{"in_position", ATTR_POSITION},
                     {"in_normal", ATTR_NORMAL},
                     {"in_tangent", ATTR_TANGENT},
                     {"in_uv", ATTR_UV},
                     {"in_weights", ATTR_WEIGHTS},
                     {"in_joints", ATTR_JOINTS}},
                    "scene inputs");
    check_interface(q, p, GL_PROGRAM_OUTPUT, {{"out_color", FRAG_COLOR}}, "scene outputs");
    check_interface(q, p, GL_UNIFORM,
                    {{"u_view_projection", U_SCENE_VIEW_PROJECTION},
                     {"u_skinned", U_SCENE_SKINNED},
                     {"u_eye", U_SCENE_EYE},
                     {"u_light_count", U_SCENE_LIGHT_COUNT},
                     {"u_ibl", U_SCENE_IBL},
                     {"u_prefilter_lod", U_SCENE_PREFILTER_LOD},
                     {"u_probe_split", U_SCENE_PROBE_SPLIT},
                     {"u_joints[0]", U_SCENE_JOINTS},
                     {"u_lights[0]", U_SCENE_LIGHTS},
                     {"u_albedo", TEX_ALBEDO},
                     {"u_normal", TEX_NORMAL},
                     {"u_irradiance", TEX_IRRADIANCE},
                     {"u_prefiltered", TEX_PREFILTERED},
                     {"u_brdf_lut", TEX_BRDF_LUT},
                     {"u_corridor_irradiance", TEX_CORRIDOR_IRRADIANCE},
                     {"u_corridor_prefiltered", TEX_CORRIDOR_PREFILTERED},
                     // the look
                     {"u_light_shadow[0]", U_SCENE_LIGHT_SHADOW},
                     {"u_emission[0]", U_SCENE_EMISSION},
                     {"u_visor", U_SCENE_VISOR},
                     {"u_occlusion_min", U_SCENE_OCCLUSION_MIN},
                     {"u_occlusion_scale", U_SCENE_OCCLUSION_SCALE},
                     {"u_sphere_count", U_SCENE_SPHERE_COUNT},
                     {"u_spheres[0]", U_SCENE_SPHERES},
                     {"u_probes", U_SCENE_PROBES},
                     {"u_light_range", U_SCENE_LIGHT_RANGE},
                     {"u_lamp_layer", U_SCENE_LAMP_LAYER},
                     {"u_shadow", TEX_SHADOW},
                     {"u_occlusion", TEX_OCCLUSION}},
                    "scene uniforms");
}

TEST_F(Layout, ShadowAndVoxelPrograms)
{
    unsigned shadow = linked(gl_program(shader_scene_vert, shader_shadow_frag));
    unsigned voxel = linked(gl_program(shader_scene_vert, shader_voxel_frag));
    ASSERT_TRUE(shadow && voxel);
    const Expected vertex = {{"u_view_projection", U_SCENE_VIEW_PROJECTION},
                             {"u_skinned", U_SCENE_SKINNED},
                             {"u_joints[0]", U_SCENE_JOINTS}};
    Expected expected = vertex;
    expected["u_light"] = U_SHADOW_LIGHT;
    check_interface(q, shadow, GL_UNIFORM, expected, "shadow uniforms");
    expected = vertex;
    expected["u_min"] = U_VOXEL_MIN;
    expected["u_scale"] = U_VOXEL_SCALE;
    expected["u_volume"] = IMG_VOXEL;
    check_interface(q, voxel, GL_UNIFORM, expected, "voxel uniforms");
}

TEST_F(Layout, LookPrograms)
{
    unsigned bloom = linked(gl_program(shader_post_vert, shader_bloom_frag));
    unsigned fxaa = linked(gl_program(shader_post_vert, shader_fxaa_frag));
    unsigned check = linked(gl_compute_program(shader_value_check_comp));
    ASSERT_TRUE(bloom && fxaa && check);
    check_interface(
        q, bloom, GL_UNIFORM,
        {{"u_source", TEX_BLOOM_SOURCE}, {"u_detail", TEX_BLOOM_DETAIL}, {"u_up", U_BLOOM_UP}},
        "bloom uniforms");
    check_interface(q, fxaa, GL_UNIFORM, {{"u_source", TEX_AA_SOURCE}}, "fxaa uniforms");
    check_interface(q, check, GL_UNIFORM, {{"u_image", IMG_CHECK}}, "value check uniforms");
}

TEST_F(Layout, FullScreenPrograms)
{
    unsigned post = linked(gl_program(shader_post_vert, shader_post_frag));
    ASSERT_TRUE(post);
    check_interface(q, post, GL_PROGRAM_OUTPUT, {{"out_color", FRAG_COLOR}}, "post outputs");
    check_interface(q, post, GL_UNIFORM,
                    {{"u_exposure", U_POST_EXPOSURE},
                     {"u_hdr", TEX_POST_HDR},
                     {"u_bloom", TEX_POST_BLOOM},
                     {"u_time", U_POST_TIME}},
                    "post uniforms");
    unsigned sky = linked(gl_program(shader_post_vert, shader_sky_frag));
    ASSERT_TRUE(sky);
    check_interface(q, sky, GL_UNIFORM,
                    {{"u_inverse_view_projection", U_SKY_INVERSE_VIEW_PROJECTION},
                     {"u_environment", TEX_SKY_ENVIRONMENT}},
                    "sky uniforms");
}

TEST_F(Layout, OverlayPrograms)
{
    unsigned text = linked(gl_program(shader_overlay_vert, shader_overlay_text_frag));
    unsigned screen = linked(gl_program(shader_overlay_vert, shader_overlay_frag));
    ASSERT_TRUE(text && screen);
    check_interface(q, text, GL_PROGRAM_OUTPUT, {{"out_color", FRAG_COLOR}}, "text outputs");
    check_interface(q, text, GL_UNIFORM,
                    {{"u_rect", U_OVERLAY_RECT},
                     {"u_extent", U_OVERLAY_EXTENT},
                     {"u_style", U_OVERLAY_STYLE},
                     {"u_color", U_OVERLAY_COLOR},
                     {"u_text[0]", U_OVERLAY_TEXT},
                     {"u_font", TEX_OVERLAY_FONT}},
                    "text uniforms");
    check_interface(q, screen, GL_UNIFORM,
                    {{"u_rect", U_OVERLAY_RECT},
                     {"u_extent", U_OVERLAY_EXTENT},
                     {"u_screen", U_OVERLAY_SCREEN},
                     {"u_pixels", U_OVERLAY_PIXELS}},
                    "screen uniforms");
}

TEST_F(Layout, IblPrograms)
{
    unsigned irradiance = linked(gl_compute_program(shader_irradiance_comp));
    unsigned prefilter = linked(gl_compute_program(shader_prefilter_comp));
    unsigned brdf_lut = linked(gl_compute_program(shader_brdf_lut_comp));
    ASSERT_TRUE(irradiance && prefilter && brdf_lut);
    check_interface(q, irradiance, GL_UNIFORM,
                    {{"u_lod", U_IRRADIANCE_LOD},
                     {"u_phi_steps", U_IRRADIANCE_PHI_STEPS},
                     {"u_theta_steps", U_IRRADIANCE_THETA_STEPS},
                     {"u_environment", TEX_IBL_ENVIRONMENT},
                     {"u_out", IMG_IBL_OUT}},
                    "irradiance uniforms");
    check_interface(q, prefilter, GL_UNIFORM,
                    {{"u_roughness", U_PREFILTER_ROUGHNESS},
                     {"u_samples", U_PREFILTER_SAMPLES},
                     {"u_environment_size", U_PREFILTER_ENVIRONMENT_SIZE},
                     {"u_environment", TEX_IBL_ENVIRONMENT},
                     {"u_out", IMG_IBL_OUT}},
                    "prefilter uniforms");
    check_interface(q, brdf_lut, GL_UNIFORM,
                    {{"u_samples", U_BRDF_LUT_SAMPLES}, {"u_out", IMG_IBL_OUT}},
                    "brdf_lut uniforms");
}
