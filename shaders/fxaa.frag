#version 460
#include "layout.glsl"
// Post anti-aliasing in the manner of Lottes' FXAA (the variant for consoles, 2011): where the
// luma around a pixel varies by more than a threshold, estimate the edge's direction from its
// four diagonal neighbours' luma, and blur along it: two taps a sixth of the way out each side, then two
// more at half the span if the wider blend stays within the local luma range (else it crossed
// the edge, and the narrow one is kept). Reads the post pass's display-encoded colour, luma in
// alpha; writes the framebuffer.
layout(location = VARY_SCREEN_UV) in vec2 v_uv;
layout(binding = TEX_AA_SOURCE) uniform sampler2D u_source;
layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    ivec2 size = textureSize(u_source, 0);
    vec2 h = 1.0 / vec2(size);
    // The luma around: the pixel and its four diagonal neighbours, read unfiltered (a fifth of
    // the texel reads of four 2x2 means: llvmpipe's time goes on texel reads), clamped at the
    // edges.
    ivec2 at = ivec2(v_uv * vec2(size));
    vec4 centre = texelFetch(u_source, at, 0);
    float sw = texelFetch(u_source, max(at - 1, 0), 0).a,
          ne = texelFetch(u_source, min(at + 1, size - 1), 0).a,
          nw = texelFetch(u_source, clamp(at + ivec2(-1, 1), ivec2(0), size - 1), 0).a,
          se = texelFetch(u_source, clamp(at + ivec2(1, -1), ivec2(0), size - 1), 0).a;
    float lo = min(centre.a, min(min(nw, ne), min(sw, se)));
    float hi = max(centre.a, max(max(nw, ne), max(sw, se)));
    out_color = vec4(centre.rgb, 1.0);
    if (hi - lo < max(0.05, hi * 0.125)) return; // flat enough (the grain stays below this)
    // Along the edge: perpendicular to the luma gradient; scaled so that its smaller component
    // is about one pixel, at most eight pixels long.
    vec2 dir = vec2(sw + se - nw - ne, ne + se - nw - sw);
    dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + max((nw + ne + sw + se) * 0.03125, 0.008)),
                -8.0, 8.0) * h;
    vec3 a = (texture(u_source, v_uv - dir / 6.0).rgb + texture(u_source, v_uv + dir / 6.0).rgb) * 0.5;
    vec3 b = a * 0.5 + (texture(u_source, v_uv - dir * 0.5).rgb + texture(u_source, v_uv + dir * 0.5).rgb) * 0.25;
    float luma = dot(b, vec3(0.299, 0.587, 0.114));
    out_color.rgb = luma < lo || luma > hi ? a : b;
}
