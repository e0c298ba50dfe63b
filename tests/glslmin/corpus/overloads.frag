#version 460
layout(location = 0) out vec4 color;
float blend(float a, float b) { return a * 0.25 + b * 0.75; }
vec2 blend(vec2 a, vec2 b) { return a * 0.25 + b * 0.75; }
vec3 blend(vec3 a, vec3 b) { return mix(a, b, 0.75); }
float pick(int i) { return float(i) * 2.0; }
float pick(float f) { return f * 0.5; }
void main()
{
    float x = blend(1.0, 2.0);
    vec2 y = blend(vec2(1.0), vec2(0.0, 1.0));
    vec3 z = blend(vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, 1.0));
    // must stay pick(int): folding 1 -> 1. or 2. -> 2 would change the overload
    color = vec4(x + pick(1) + pick(2.0), y, z.x + z.z);
}
