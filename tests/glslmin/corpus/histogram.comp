#version 460
// Auto exposure, first pass: a 64-bin histogram of log luminance, built in shared memory by
// each work group and added to the global histogram with atomics.
layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = 0) uniform sampler2D u_hdr;
layout(std430, binding = 1) buffer Histogram { uint bins[64]; };
layout(location = 0) uniform vec2 u_log_range;   // min log2 luminance, 1 / (max - min)

const uint BIN_COUNT = 64u;
const float EPSILON = 0.0001;

shared uint local_bins[64];

uint bin_of(vec3 color)
{
    float luma = dot(color, vec3(0.2126, 0.7152, 0.0722));
    if (luma < EPSILON)
        return 0u;
    float position = clamp((log2(luma) - u_log_range.x) * u_log_range.y, 0.0, 1.0);
    return uint(position * float(BIN_COUNT - 2u) + 1.0);
}

void main()
{
    uint local_index = gl_LocalInvocationIndex;
    if (local_index < BIN_COUNT)
        local_bins[local_index] = 0u;
    barrier();
    ivec2 size = textureSize(u_hdr, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x < size.x && pixel.y < size.y) {
        vec3 color = texelFetch(u_hdr, pixel, 0).rgb;
        atomicAdd(local_bins[bin_of(color)], 1u);
    }
    barrier();
    if (local_index < BIN_COUNT)
        atomicAdd(bins[local_index], local_bins[local_index]);
}
