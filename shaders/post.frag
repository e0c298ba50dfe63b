#version 460
#include "../src/config.h"
#include "layout.glsl"
// HDR to display: the bloom mixed in (a convex mix, so no energy is added), a vignette, exposure,
// the ACES filmic tone curve (Narkowicz's 2015 fit of the ACES reference rendering transform),
// the sRGB transfer function (IEC 61966-2-1, piecewise: linear below 0.0031308,
// 1.055 x^(1/2.4) - 0.055 above), then film grain that dithers the 8-bit store. With post AA the
// result goes to an RGBA8 target with its luma in alpha (shaders/fxaa.frag), else out.
layout(location = VARY_SCREEN_UV) in vec2 v_uv;
layout(binding = TEX_POST_HDR) uniform sampler2D u_hdr;
layout(binding = TEX_POST_BLOOM) uniform sampler2D u_bloom;
layout(location = U_POST_EXPOSURE) uniform float u_exposure;
layout(location = U_POST_TIME) uniform float u_time;
layout(location = FRAG_COLOR) out vec4 out_color;

// An integer mixing hash (the content's hash_u32): white noise from a pixel and a frame.
uint mix_bits(uint x)
{
    x = (x ^ x >> 16) * 0x7feb352du;
    x = (x ^ x >> 15) * 0x846ca68bu;
    return x ^ x >> 16;
}

void main()
{
    vec2 c = v_uv - 0.5;
#if LOOK_CHROMATIC_ABERRATION
    // A lens's lateral colour: red imaged a little larger than green, blue a little smaller.
    vec3 x = vec3(texture(u_hdr, v_uv + c * CHROMATIC_ABERRATION).r, texture(u_hdr, v_uv).g,
                  texture(u_hdr, v_uv - c * CHROMATIC_ABERRATION).b);
#else
    vec3 x = texture(u_hdr, v_uv).rgb;
#endif
#if LOOK_BLOOM
    x = mix(x, texture(u_bloom, v_uv).rgb, BLOOM_STRENGTH);
#endif
#if LOOK_VIGNETTE
    x *= 1.0 - VIGNETTE_AMOUNT * 2.0 * dot(c, c); // (the corners at 1 - VIGNETTE_AMOUNT)
#endif
    x *= u_exposure;
    x = clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    x = mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, x));
#if LOOK_GRAIN
    // Triangular noise (the sum of two uniform ones) of +-GRAIN_AMOUNT, the same on all three
    // channels like a monochrome film's grain: it also dithers the 8-bit store, so that the
    // dark corridor's gradients do not band.
    // (one hash: its two 16-bit halves are the two uniform numbers; the frame counted at 60 per
    // second, so that a time a rounding apart, as the exe's x87 parser may read it, gives the
    // same grain)
    uint h = mix_bits(uint(gl_FragCoord.x) * 0x9E3779B9u ^ uint(gl_FragCoord.y) * 0x85EBCA6Bu ^
                      uint(u_time * 60.0 + 0.5));
    x += (float(h >> 16) + float(h & 0xFFFFu)) * (GRAIN_AMOUNT / 65536.0) - GRAIN_AMOUNT;
#endif
#if LOOK_FXAA
    out_color = vec4(x, dot(x, vec3(0.299, 0.587, 0.114)));
#else
    out_color = vec4(x, 1.0);
#endif
}
