#include "precompute/ibl.h"
#include "config.h"
#include "gl/gl_util.h"
#include "shaders.h"
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <math.h>

namespace {

struct Programs {
    unsigned irradiance, prefilter, brdf_lut;
};
Programs programs;

// Per face: the direction through the face's centre and the directions of +s and +t (GL's
// cube map addressing, see cube_direction in shaders/brdf.glsl).
const signed char FACE_AXES[6][3][3] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
};

void dispatch_cube(unsigned target, int level, int size)
{
    gl.BindImageTexture(0, target, level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    gl.DispatchCompute((size + 7) / 8, (size + 7) / 8, 6);
    gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace

bool ibl_init()
{
    gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    programs.irradiance = gl_compute_program(shader_irradiance_comp);
    programs.prefilter = gl_compute_program(shader_prefilter_comp);
    programs.brdf_lut = gl_compute_program(shader_brdf_lut_comp);
    return programs.irradiance && programs.prefilter && programs.brdf_lut;
}

glm::mat4 ibl_face_view_projection(int face, glm::vec3 point)
{
    // Camera space: x along +s, y along +t, looking down -z = the face's centre direction, so
    // that a standard 90-degree projection sends direction c + s a + t b to NDC (s, t).
    glm::mat4 view(1);
    for (int row = 0; row < 3; ++row) {
        glm::vec3 axis(FACE_AXES[face][(row + 1) % 3][0], FACE_AXES[face][(row + 1) % 3][1],
                       FACE_AXES[face][(row + 1) % 3][2]);
        if (row == 2) axis = -axis;
        for (int col = 0; col < 3; ++col) view[col][row] = axis[col];
        view[3][row] = -glm::dot(axis, point);
    }
    return glm::perspective(1.57079633f, 1.f, PROBE_NEAR, PROBE_FAR) * view;
}

void ibl_render_probe(unsigned cube, int size, glm::vec3 point, IblDrawFn draw, void* user)
{
    unsigned framebuffer;
    gl.CreateFramebuffers(1, &framebuffer);
    unsigned depth = gl_texture_2d(GL_DEPTH_COMPONENT32F, size, size, 1, false);
    gl.NamedFramebufferTexture(framebuffer, GL_DEPTH_ATTACHMENT, depth, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, size, size);
    // Half of the faces flip handedness: draw both sides, the depth test sorts them.
    gl.Disable(GL_CULL_FACE);
    for (int face = 0; face < 6; ++face) {
        gl.NamedFramebufferTextureLayer(framebuffer, GL_COLOR_ATTACHMENT0, cube, 0, face);
        gl.ClearColor(0, 0, 0, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw(ibl_face_view_projection(face, point), point, user);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &framebuffer);
    gl.DeleteTextures(1, &depth);
    gl.GenerateTextureMipmap(cube);
}

unsigned ibl_irradiance(unsigned environment, int environment_size)
{
    unsigned out = gl_cube_map(GL_RGBA16F, IRRADIANCE_SIZE, 1);
    // Read the environment at the mip whose texel spans about one step of the stepping, so
    // that the coarse stepping does not alias: a face spans pi / 2 over its size.
    float phi_step = 6.2831853f / IRRADIANCE_PHI_STEPS, theta_step = 1.5707963f / IRRADIANCE_THETA_STEPS;
    float step = phi_step > theta_step ? phi_step : theta_step;
    float lod = log2f(step * environment_size / 1.5707963f);
    gl.UseProgram(programs.irradiance);
    gl.BindTextureUnit(0, environment);
    gl.Uniform1f(0, lod > 0 ? lod : 0);
    gl.Uniform1i(1, IRRADIANCE_PHI_STEPS);
    gl.Uniform1i(2, IRRADIANCE_THETA_STEPS);
    dispatch_cube(out, 0, IRRADIANCE_SIZE);
    return out;
}

unsigned ibl_prefilter(unsigned environment, int environment_size)
{
    unsigned out = gl_cube_map(GL_RGBA16F, PREFILTER_SIZE, PREFILTER_LEVELS);
    gl.UseProgram(programs.prefilter);
    gl.BindTextureUnit(0, environment);
    gl.Uniform1f(2, float(environment_size));
    for (int level = 0; level < PREFILTER_LEVELS; ++level) {
        gl.Uniform1f(0, float(level) / (PREFILTER_LEVELS - 1));
        // Roughness 0 reflects one direction: one sample (h = n) reproduces the environment.
        gl.Uniform1i(1, level ? PREFILTER_SAMPLES : 1);
        dispatch_cube(out, level, PREFILTER_SIZE >> level);
    }
    return out;
}

unsigned ibl_brdf_lut()
{
    unsigned out = gl_texture_2d(GL_RG16F, BRDF_LUT_SIZE, BRDF_LUT_SIZE, 1, false);
    gl.UseProgram(programs.brdf_lut);
    gl.Uniform1i(0, BRDF_LUT_SAMPLES);
    gl.BindImageTexture(0, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
    gl.DispatchCompute((BRDF_LUT_SIZE + 7) / 8, (BRDF_LUT_SIZE + 7) / 8, 1);
    gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    return out;
}
