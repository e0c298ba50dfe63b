#version 460
// The split-sum BRDF table (eq. 3.2-3.4): x = n.v, y = roughness, both at texel centres
// ((i + 0.5) / size). red = scale of F0, green = bias; GGX importance sampling, k = r^2 / 2.
#include "brdf.glsl"
#include "layout.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = IMG_IBL_OUT, rg16f) uniform writeonly image2D u_out;
layout(location = U_BRDF_LUT_SAMPLES) uniform int u_samples;

void main()
{
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_out);
    if (id.x >= size.x || id.y >= size.y) return;
    vec2 c = (vec2(id) + 0.5) / vec2(size);
    float nv = c.x, roughness = c.y, alpha = roughness * roughness;
    float k = roughness * roughness * 0.5;
    vec3 v = vec3(sqrt(max(1.0 - nv * nv, 0.0)), 0, nv);
    mat3 frame = mat3(1);
    vec2 sum = vec2(0);
    for (int i = 0; i < u_samples; ++i) {
        vec3 h = sample_ggx(hammersley(uint(i), uint(u_samples)), frame, alpha);
        float vh = dot(v, h);
        vec3 l = 2.0 * vh * h - v;
        if (l.z > 0.0) {
            // f (n.l) / pdf with pdf = D (n.h) / (4 v.h): G (v.h) / ((n.h) (n.v)).
            float g = geometry_smith(nv, l.z, k) * max(vh, 0.0) / (h.z * nv);
            float fc = pow(clamp(1.0 - vh, 0.0, 1.0), 5.0); // (pow of a negative base: NaN)
            sum += vec2(1.0 - fc, fc) * g;
        }
    }
    imageStore(u_out, id, vec4(sum / float(u_samples), 0, 0));
}
