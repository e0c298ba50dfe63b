#version 460
#include "../src/config.h"
#include "layout.glsl"
// Shadow cubes (src/render/shadow_pass.cpp): the distance from the light over SHADOW_FAR as the
// depth, so that every face and every PCF tap compares the same radial measure. Pushed back by
// the distance's change across one and a half texels (a slope-scaled bias: a surface seen at a
// grazing angle differs most from texel to texel) plus a centimetre: no acne, and a surface
// facing the light, like the floor under the robot's feet, is pushed by almost nothing.
layout(location = VARY_POSITION) in vec3 v_position;
layout(location = U_SHADOW_LIGHT) uniform vec3 u_light;

void main()
{
    float d = length(v_position - u_light);
    gl_FragDepth = (d + 1.5 * fwidth(d) + 0.01) / SHADOW_FAR;
}
