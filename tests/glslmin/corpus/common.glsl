// shared snippet: include-only, guarded by the include-once rule
const float PI = 3.14159265;
float saturate(float x) { return clamp(x, 0.0, 1.0); }
vec3 saturate(vec3 x) { return clamp(x, vec3(0.0), vec3(1.0)); }
#include "nested.glsl"
