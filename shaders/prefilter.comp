#version 460
// One mip level of the pre-filtered environment: GGX importance sampling with the Hammersley
// set, assuming v = n = r, each sample weighted by n.l and the sum divided by the total weight.
// Each sample reads the environment at the mip whose texel matches the sample's solid angle
// (1 / (N pdf)), so few samples give a smooth result instead of noise.
#include "brdf.glsl"
#include "layout.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = TEX_IBL_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = IMG_IBL_OUT, rgba16f) uniform writeonly imageCube u_out;
layout(location = U_PREFILTER_ROUGHNESS) uniform float u_roughness;
layout(location = U_PREFILTER_SAMPLES) uniform int u_samples;
layout(location = U_PREFILTER_ENVIRONMENT_SIZE) uniform float u_environment_size; // face size of the environment's mip 0

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    int size = imageSize(u_out).x;
    if (id.x >= size || id.y >= size) return;
    vec3 n = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(size) * 2.0 - 1.0);
    mat3 frame = frame_around(n);
    float alpha = u_roughness * u_roughness;
    float texel_solid_angle = 4.0 * PI / (6.0 * u_environment_size * u_environment_size);
    vec3 sum = vec3(0);
    float weight = 0.0;
    for (int i = 0; i < u_samples; ++i) {
        vec3 h = sample_ggx(hammersley(uint(i), uint(u_samples)), frame, alpha);
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nl = dot(n, l);
        if (nl > 0.0) {
            // pdf of l = D (n.h) / (4 v.h) = D / 4 with v = n.
            float lod = alpha > 0.0
                ? max(0.5 * log2(4.0 / (float(u_samples) * ndf_ggx(dot(n, h), alpha) *
                                         texel_solid_angle)) + 1.0, 0.0)
                : 0.0;
            sum += textureLod(u_environment, l, lod).rgb * nl;
            weight += nl;
        }
    }
    imageStore(u_out, id, vec4(sum / weight, 1));
}
