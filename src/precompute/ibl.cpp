#include "precompute/ibl.h"
#include "config.h"
#include "gl/gl_util.h"
#include "layout.glsl"
#include "shaders.h"
#include <glm/gtc/type_ptr.hpp>
#include <math.h>

namespace {

struct Programs {
    unsigned irradiance, prefilter, brdf_lut;
};
Programs programs;

void dispatch_cube(unsigned target, int level, int size)
{
    gl.BindImageTexture(IMG_IBL_OUT, target, level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    gl.DispatchCompute((size + 7) / 8, (size + 7) / 8, 6);
    gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace

bool ibl_init()
{
    gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    programs.irradiance = gl_compute_program(shader_irradiance_comp);
    programs.prefilter = gl_compute_program(shader_prefilter_comp);
    programs.brdf_lut = gl_compute_program(shader_brdf_lut_comp);
    return programs.irradiance && programs.prefilter && programs.brdf_lut;
}

unsigned ibl_irradiance(unsigned environment, int environment_size)
{
    unsigned out = gl_cube_map(GL_RGBA16F, IRRADIANCE_SIZE, 1);
    // Read the environment at the mip whose texel spans about one step of the stepping, so
    // that the coarse stepping does not alias: a face spans pi / 2 over its size.
    float phi_step = 6.2831853f / IRRADIANCE_PHI_STEPS,
          theta_step = 1.5707963f / IRRADIANCE_THETA_STEPS;
    float step = phi_step > theta_step ? phi_step : theta_step;
    float lod = log2f(step * environment_size / 1.5707963f);
    gl.UseProgram(programs.irradiance);
    gl.BindTextureUnit(TEX_IBL_ENVIRONMENT, environment);
    gl.Uniform1f(U_IRRADIANCE_LOD, lod > 0 ? lod : 0);
    gl.Uniform1i(U_IRRADIANCE_PHI_STEPS, IRRADIANCE_PHI_STEPS);
    gl.Uniform1i(U_IRRADIANCE_THETA_STEPS, IRRADIANCE_THETA_STEPS);
    dispatch_cube(out, 0, IRRADIANCE_SIZE);
    return out;
}

unsigned ibl_prefilter(unsigned environment, int environment_size)
{
    unsigned out = gl_cube_map(GL_RGBA16F, PREFILTER_SIZE, PREFILTER_LEVELS);
    gl.UseProgram(programs.prefilter);
    gl.BindTextureUnit(TEX_IBL_ENVIRONMENT, environment);
    gl.Uniform1f(U_PREFILTER_ENVIRONMENT_SIZE, float(environment_size));
    for (int level = 0; level < PREFILTER_LEVELS; ++level) {
        gl.Uniform1f(U_PREFILTER_ROUGHNESS, float(level) / (PREFILTER_LEVELS - 1));
        // Roughness 0 reflects one direction: one sample (h = n) reproduces the environment.
        gl.Uniform1i(U_PREFILTER_SAMPLES, level ? PREFILTER_SAMPLES : 1);
        dispatch_cube(out, level, PREFILTER_SIZE >> level);
    }
    return out;
}

unsigned ibl_brdf_lut()
{
    unsigned out = gl_texture_2d(GL_RG16F, BRDF_LUT_SIZE, BRDF_LUT_SIZE, 1, false);
    gl.UseProgram(programs.brdf_lut);
    gl.Uniform1i(U_BRDF_LUT_SAMPLES, BRDF_LUT_SAMPLES);
    gl.BindImageTexture(IMG_IBL_OUT, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
    gl.DispatchCompute((BRDF_LUT_SIZE + 7) / 8, (BRDF_LUT_SIZE + 7) / 8, 1);
    gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    return out;
}
