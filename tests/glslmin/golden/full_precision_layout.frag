#version 460 core
#extension GL_ARB_shading_language_420pack : enable
precision highp float;precision mediump int;layout(early_fragment_tests)in;layout(origin_upper_left)in vec4 gl_FragCoord;layout(location=2)in highp vec3 c;layout(location=3)noperspective in vec2 d;layout(location=0,index=0)out vec4 b;layout(binding=1)uniform sampler2D albedoTex;layout(location=4)uniform lowp float a;flat in int unlocated;void main(){b=vec4(texture(albedoTex,d).rgb*normalize(c)*(a*float(unlocated)),gl_FragCoord.x);}
