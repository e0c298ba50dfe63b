#version 460 core
#extension GL_ARB_shading_language_420pack : enable
precision highp float;
precision mediump int;
layout(early_fragment_tests) in;
layout(origin_upper_left) in vec4 gl_FragCoord;
layout(location = 2) in highp vec3 vNormal;
layout(location = 3) noperspective in vec2 vUv;
layout(location = 0, index = 0) out vec4 outColor;
layout(binding = 1) uniform sampler2D albedoTex;
layout(location = 4) uniform lowp float gain;
flat in int unlocated;
void main()
{
    highp vec3 n = normalize(vNormal);
    mediump float g = gain * float(unlocated);
    outColor = vec4(texture(albedoTex, vUv).rgb * n * g, gl_FragCoord.x);
}
