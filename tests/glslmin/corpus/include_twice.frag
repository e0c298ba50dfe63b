#version 460
#include "nested.glsl"
#include "common.glsl"
#include "nested.glsl"
layout(location = 0) out vec4 o;
void main() { o = vec4(sq(2.0), saturate(0.5), 0.0, 1.0); }
