#version 460
#include "layout.glsl"
// The NaN / Inf / absurd-value marker (src/render/value_check_pass.cpp, builds with
// INTRO_DIAGNOSTICS): counts the texels of a float target that are NaN, infinite, negative or
// above 10^4 (a hundred times the brightest lamp), and paints them a glaring magenta so that a
// rendered frame shows where.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = IMG_CHECK, rgba16f) uniform image2D u_image;
layout(std430, binding = BUF_CHECK) buffer Counts { uint counts[4]; };

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_image)))) return;
    vec4 c = imageLoad(u_image, p);
    bvec4 bad = bvec4(any(isnan(c)), any(isinf(c)), any(lessThan(c, vec4(0))),
                      any(greaterThan(c, vec4(1e4))));
    if (!any(bad)) return;
    for (int i = 0; i < 4; ++i)
        if (bad[i]) atomicAdd(counts[i], 1u);
    imageStore(u_image, p, vec4(100, 0, 100, 1));
}
