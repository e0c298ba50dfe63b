#version 460
#include "layout.glsl"
// Background of the material scene: the environment cube seen through the camera.
layout(location = VARY_SCREEN_UV) in vec2 v_uv;
layout(binding = TEX_SKY_ENVIRONMENT) uniform samplerCube u_environment;
layout(location = U_SKY_INVERSE_VIEW_PROJECTION) uniform mat4 u_inverse_view_projection;
layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    vec4 p = u_inverse_view_projection * vec4(v_uv * 2.0 - 1.0, 1.0, 1.0);
    out_color = vec4(textureLod(u_environment, p.xyz / p.w, 0.0).rgb, 1.0);
}
