#version 460
// Bloom, upsample pass: a 3x3 tent filter on the smaller mip, added to the current one.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_smaller;
layout(binding = 1) uniform sampler2D u_current;
layout(location = 0) uniform vec2 u_smaller_texel;
layout(location = 1) uniform float u_radius;
layout(location = 2) uniform float u_intensity;
layout(location = 0) out vec4 out_color;

vec3 tap(vec2 offset)
{
    return texture(u_smaller, v_uv + offset * u_smaller_texel * u_radius).rgb;
}

void main()
{
    vec3 sum = tap(vec2(0.0, 0.0)) * 4.0;
    sum += (tap(vec2(-1.0, 0.0)) + tap(vec2(1.0, 0.0)) + tap(vec2(0.0, -1.0)) + tap(vec2(0.0, 1.0))) * 2.0;
    sum += tap(vec2(-1.0, -1.0)) + tap(vec2(1.0, -1.0)) + tap(vec2(-1.0, 1.0)) + tap(vec2(1.0, 1.0));
    vec3 upsampled = sum / 16.0;
    vec3 current = texture(u_current, v_uv).rgb;
    out_color = vec4(current + upsampled * u_intensity, 1.0);
}
