#version 460
// An FXAA-like edge smoother: find the local luma contrast, skip flat areas, estimate the
// edge direction from the luma gradient and blend along it.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_color;
layout(location = 0) uniform vec2 u_texel;
layout(location = 0) out vec4 out_color;

const float EDGE_THRESHOLD = 0.125;
const float EDGE_THRESHOLD_MIN = 0.0312;
const float SPAN_MAX = 8.0;
const float REDUCE_MUL = 0.125;
const float REDUCE_MIN = 0.0078125;

float luma(vec3 c)
{
    return dot(c, vec3(0.299, 0.587, 0.114));
}

void main()
{
    vec3 center = texture(u_color, v_uv).rgb;
    float luma_center = luma(center);
    float luma_nw = luma(texture(u_color, v_uv + vec2(-1.0, -1.0) * u_texel).rgb);
    float luma_ne = luma(texture(u_color, v_uv + vec2(1.0, -1.0) * u_texel).rgb);
    float luma_sw = luma(texture(u_color, v_uv + vec2(-1.0, 1.0) * u_texel).rgb);
    float luma_se = luma(texture(u_color, v_uv + vec2(1.0, 1.0) * u_texel).rgb);
    float luma_min = min(luma_center, min(min(luma_nw, luma_ne), min(luma_sw, luma_se)));
    float luma_max = max(luma_center, max(max(luma_nw, luma_ne), max(luma_sw, luma_se)));
    float contrast = luma_max - luma_min;
    if (contrast < max(EDGE_THRESHOLD_MIN, luma_max * EDGE_THRESHOLD)) {
        out_color = vec4(center, 1.0);
        return;
    }
    vec2 direction = vec2(-((luma_nw + luma_ne) - (luma_sw + luma_se)),
                          (luma_nw + luma_sw) - (luma_ne + luma_se));
    float reduce = max((luma_nw + luma_ne + luma_sw + luma_se) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    float scale = 1.0 / (min(abs(direction.x), abs(direction.y)) + reduce);
    direction = clamp(direction * scale, vec2(-SPAN_MAX), vec2(SPAN_MAX)) * u_texel;
    vec3 near_pair = 0.5 * (texture(u_color, v_uv + direction * (1.0 / 3.0 - 0.5)).rgb +
                            texture(u_color, v_uv + direction * (2.0 / 3.0 - 0.5)).rgb);
    vec3 far_pair = near_pair * 0.5 + 0.25 * (texture(u_color, v_uv + direction * -0.5).rgb +
                                              texture(u_color, v_uv + direction * 0.5).rgb);
    float luma_far = luma(far_pair);
    vec3 result = luma_far < luma_min || luma_far > luma_max ? near_pair : far_pair;
    out_color = vec4(result, 1.0);
}
