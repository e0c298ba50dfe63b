#version 460
// Irradiance cube map by the uniform hemisphere stepping of eq. 3.1: phi over [0, 2 pi) in N1
// steps, theta over [0, pi / 2) in N2 steps, weight cos(theta) sin(theta), sum * pi / (N1 N2).
// Convention: the stored value is E / pi, the cosine-weighted mean radiance, i.e. the radiance a
// white Lambert surface reflects; the scene multiplies it by kd * albedo with no 1 / pi.
#include "brdf.glsl"
#include "layout.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = TEX_IBL_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = IMG_IBL_OUT, rgba16f) uniform writeonly imageCube u_out;
layout(location = U_IRRADIANCE_LOD) uniform float u_lod; // environment mip sampled (pre-blurred to the step)
layout(location = U_IRRADIANCE_PHI_STEPS) uniform int u_phi_steps;
layout(location = U_IRRADIANCE_THETA_STEPS) uniform int u_theta_steps;

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    int size = imageSize(u_out).x;
    if (id.x >= size || id.y >= size) return;
    mat3 frame = frame_around(cube_direction(id.z, (vec2(id.xy) + 0.5) / float(size) * 2.0 - 1.0));
    vec3 sum = vec3(0);
    for (int i = 0; i < u_phi_steps; ++i) {
        float phi = 2.0 * PI * float(i) / float(u_phi_steps);
        for (int j = 0; j < u_theta_steps; ++j) {
            float theta = 0.5 * PI * float(j) / float(u_theta_steps);
            vec3 l = frame * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
            sum += textureLod(u_environment, l, u_lod).rgb * cos(theta) * sin(theta);
        }
    }
    imageStore(u_out, id, vec4(sum * PI / float(u_phi_steps * u_theta_steps), 1));
}
