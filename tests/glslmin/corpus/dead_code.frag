#version 460
layout(location = 0) out vec4 o;
layout(location = 3) uniform float keptByLocation;
uniform float unusedUniform;
layout(binding = 2) uniform sampler2D keptByBinding;
float unusedGlobal = 3.0;
const float unusedConst = 1.0;
float counter = 0.0;
float sideEffect() { counter += 1.0; return counter; }
float unusedHelper(float x) { return x * 2.0; }
float onlyUsedByUnused(float x) { return x + 1.0; }
float unusedCaller(float x) { return onlyUsedByUnused(x); }
float used(float x) { return x * 0.5; }
struct Unused { float a; };
void main()
{
    float a = 1.0;
    float b = 2.0;            // unused
    float c = b * 3.0;        // unused, makes b unused too
    float d = sideEffect();   // unused but has a side effect: kept
    vec3 e;                   // unused
    o = vec4(used(a), counter, 0.0, 1.0);
}
