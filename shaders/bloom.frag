#version 460
#include "layout.glsl"
// The bloom's dual filter (after Bjorge's dual Kawase filter, SIGGRAPH 2015), one level per
// draw (src/render/bloom_pass.cpp). Every filter's weights sum to one and the mix going up is
// convex, so the glow carries the radiance's energy, only spread out.
layout(location = VARY_SCREEN_UV) in vec2 v_uv;
layout(binding = TEX_BLOOM_SOURCE) uniform sampler2D u_source;
layout(binding = TEX_BLOOM_DETAIL) uniform sampler2D u_detail;
layout(location = U_BLOOM_UP) uniform float u_up;
layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    vec2 h = 1.0 / vec2(textureSize(u_source, 0)); // a source texel
    vec3 c;
    if (u_up <= 0.0) {
        // Down to half size: the centre four times, the four diagonal taps a source texel out
        // once each; an output texel's centre lies on a corner of the source's texels, so each
        // tap is a 2x2 mean and together they cover the 4x4 source texels around it (every
        // source texel's weights over the outputs sum to a quarter: the energy stays). From the
        // HDR target to a quarter of its size (u_up < 0): the four diagonal taps alone, an exact
        // 4x4 mean (the centre's weight would favour some pixels of each 4x4 block).
        c = texture(u_source, v_uv).rgb * (u_up < 0.0 ? 0.0 : 4.0);
        for (int i = 0; i < 4; ++i)
            c += texture(u_source, v_uv + (vec2(i & 1, i >> 1) * 2.0 - 1.0) * h).rgb;
        c /= u_up < 0.0 ? 4.0 : 8.0;
    } else {
        // Up to twice the size: a tent, the four axial taps a source texel out once each, the
        // four diagonal ones half a texel out twice; then mixed with the down chain's level here
        // (the finer detail) by 1 - u_up.
        c = vec3(0);
        for (int i = 0; i < 4; ++i) {
            vec2 o = vec2(i & 1, i >> 1) * 2.0 - 1.0;
            c += texture(u_source, v_uv + o * h * 0.5).rgb * 2.0 +
                 texture(u_source, v_uv + (i < 2 ? vec2(o.x, 0) : vec2(0, o.x)) * h).rgb;
        }
        c = mix(texture(u_detail, v_uv).rgb, c / 12.0, u_up);
    }
    out_color = vec4(c, 1.0);
}
