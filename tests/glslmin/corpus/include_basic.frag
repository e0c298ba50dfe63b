#version 460 core
#include "common.glsl"
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 fragColor;
void main()
{
    float d = saturate(length(vUv - vec2(0.5, 0.5)) * 2.0);
    vec3 c = saturate(vec3(sq(d), d, PI * 0.1));
    fragColor = vec4(c, 1.0);
}
