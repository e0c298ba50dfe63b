#version 460
#include "layout.glsl"
// HDR to display: exposure, then the ACES filmic tone curve (Narkowicz's 2015 fit of the ACES
// reference rendering transform), then the sRGB transfer function (IEC 61966-2-1, piecewise:
// linear below 0.0031308, 1.055 x^(1/2.4) - 0.055 above); the framebuffer stores the result.
layout(location = VARY_SCREEN_UV) in vec2 v_uv;
layout(binding = TEX_POST_HDR) uniform sampler2D u_hdr;
layout(location = U_POST_EXPOSURE) uniform float u_exposure;
layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    vec3 x = texture(u_hdr, v_uv).rgb * u_exposure;
    x = clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    out_color = vec4(mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, x)), 1.0);
}
