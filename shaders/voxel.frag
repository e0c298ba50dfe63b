#version 460
#include "layout.glsl"
// Voxelising the static geometry (src/precompute/occlusion.cpp): each fragment marks the voxel
// just behind its surface solid, and two more behind that, so that a wall or floor a voxel
// thin still fills the coarse mips (behind: a surface exactly on a voxel boundary must not stick
// into the open side, where the cones start).
layout(location = VARY_POSITION) in vec3 v_position;
layout(location = VARY_NORMAL) in vec3 v_normal;
layout(location = U_VOXEL_MIN) uniform vec3 u_min;
layout(location = U_VOXEL_SCALE) uniform float u_scale; // voxels per metre
layout(binding = IMG_VOXEL, r8) uniform writeonly image3D u_volume;

void main()
{
    vec3 n = normalize(v_normal);
    for (int k = 0; k < 3; ++k)
        imageStore(u_volume, ivec3((v_position - n * (0.01 + float(k) / u_scale) - u_min) * u_scale),
                   vec4(1));
}
