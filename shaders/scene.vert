#version 460
#include "layout.glsl"
// Scene geometry: static room and the skinned robot share this stage.
// Every uniform and varying has an explicit location so that the minifier may rename them.

layout(location = ATTR_POSITION) in vec3 in_position;
layout(location = ATTR_NORMAL) in vec3 in_normal;
layout(location = ATTR_TANGENT) in vec3 in_tangent;
layout(location = ATTR_UV) in vec2 in_uv;
layout(location = ATTR_WEIGHTS) in vec3 in_weights;
layout(location = ATTR_JOINTS) in uvec4 in_joints; // .xyz joint ids, .w the material

layout(location = U_SCENE_VIEW_PROJECTION) uniform mat4 u_view_projection;
layout(location = U_SCENE_SKINNED) uniform int u_skinned;
// Joint matrices (world from bind), uploaded every frame.
layout(location = U_SCENE_JOINTS) uniform mat4 u_joints[LAYOUT_JOINT_COUNT];

layout(location = VARY_POSITION) out vec3 v_position;
layout(location = VARY_NORMAL) out vec3 v_normal;
layout(location = VARY_TANGENT) out vec3 v_tangent;
layout(location = VARY_UV) out vec2 v_uv;
layout(location = VARY_MATERIAL) flat out uint v_material;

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
    v_material = in_joints.w;
    gl_Position = u_view_projection * world;
}
