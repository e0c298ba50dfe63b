#version 460
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0, rgba16f) uniform readonly image2D srcImage;
layout(binding = 1, rgba16f) uniform writeonly image2D dstImage;
layout(std430, binding = 2) buffer Stats { uint counter; float values[]; };
shared vec4 tile[64];
const int RADIUS = 2;
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    uint li = gl_LocalInvocationIndex;
    tile[li] = imageLoad(srcImage, p);
    barrier();
    vec4 sum = vec4(0.0);
    for (int dx = -RADIUS; dx <= RADIUS; ++dx)
        sum += tile[(li + uint(dx + 64)) % 64u];
    uint slot = atomicAdd(counter, 1u);
    values[slot] = sum.x;
    imageStore(dstImage, p, sum / float(2 * RADIUS + 1));
}
