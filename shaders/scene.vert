#version 460
// Scene geometry: static room and the skinned robot share this stage.
// Every uniform and varying has an explicit location so that the minifier may rename them.

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(location = 4) in vec3 in_weights;
layout(location = 5) in uvec3 in_joints;
layout(location = 6) in uint in_material;

layout(location = 0) uniform mat4 u_view_projection;
layout(location = 1) uniform int u_skinned;
// Joint matrices (world from bind), uploaded every frame; JOINT_COUNT in rig.h.
layout(location = 8) uniform mat4 u_joints[23];

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec3 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) flat out uint v_material;

void main()
{
    mat4 skin = mat4(1.0);
    if (u_skinned != 0)
        skin = u_joints[in_joints.x] * in_weights.x + u_joints[in_joints.y] * in_weights.y +
               u_joints[in_joints.z] * in_weights.z;
    vec4 world = skin * vec4(in_position, 1.0);
    // Skinning matrices are rigid per joint; a blend of them stays close to rigid, so the
    // upper 3x3 serves for normals and tangents (renormalised in the fragment stage).
    v_position = world.xyz;
    v_normal = mat3(skin) * in_normal;
    v_tangent = mat3(skin) * in_tangent;
    v_uv = in_uv;
    v_material = in_material;
    gl_Position = u_view_projection * world;
}
