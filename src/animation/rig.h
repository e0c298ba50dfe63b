// The robot's rig: joint ids and bind pose. Shared contract between content (which builds each
// body around its joint, skinned to it) and animation (which poses the joints over time).
// Scene units are metres; the robot stands on y = 0 facing +z, about 2 m tall.
#pragma once
#include "layout.glsl"
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

// Laid out by hand, a limb per line:
// clang-format off
enum JointId {
    J_ROOT,   // pelvis; the walk translates it down the corridor
    J_SPINE,  // torso
    J_CHEST,
    J_NECK,
    J_HEAD,   // the robot's eyes sit in the head; the robot's view looks out from there
    J_SHOULDER_L, J_ELBOW_HELPER_L, J_ELBOW_L, J_WRIST_L, // upper arm, bend region, forearm, hand
    J_SHOULDER_R, J_ELBOW_HELPER_R, J_ELBOW_R, J_WRIST_R,
    J_HIP_L, J_KNEE_HELPER_L, J_KNEE_L, J_ANKLE_L,        // thigh, bend region, shin, foot
    J_HIP_R, J_KNEE_HELPER_R, J_KNEE_R, J_ANKLE_R,
    J_CAMERA_PIVOT, // camera rig: two joints rotating in opposite directions,
    J_CAMERA,       // the second a child of the first; the camera is read from its matrix
    JOINT_COUNT
};
// clang-format on

static_assert(JOINT_COUNT == LAYOUT_JOINT_COUNT, "shaders/layout.glsl sizes u_joints by the rig");

const unsigned char NO_JOINT = 0xFF;

// The right side's limb joints follow the left side's by RIG_SIDE_STRIDE ids (JointId order).
const int RIG_SIDE_STRIDE = J_SHOULDER_R - J_SHOULDER_L;
static_assert(J_HIP_R - J_HIP_L == RIG_SIDE_STRIDE, "arms and legs mirror alike");
// A left limb joint's counterpart on `side` (0 left, 1 right); other joints map to themselves.
inline int rig_side(int joint, int side)
{
    bool limb =
        (joint >= J_SHOULDER_L && joint <= J_WRIST_L) || (joint >= J_HIP_L && joint <= J_ANKLE_L);
    return limb ? joint + side * RIG_SIDE_STRIDE : joint;
}

// Where the robot's eyes are in bind pose (world = the head joint's frame, rotations being
// identity): in front of the visor. The robot's view looks out from here; content builds the
// visor in front of the head joint, the story's camera pivot rides on this point.
const float RIG_EYE_Y = 1.92f, RIG_EYE_Z = 0.15f;
inline glm::vec3 rig_eye() { return glm::vec3(0, RIG_EYE_Y, RIG_EYE_Z); }

// Parent and bind offset (relative to the parent) of every joint, in JointId order.
// Offsets in whole centimetres: a small table, and measures derived from it (limb lengths,
// heights) sum exactly in integers; dividing the sum by 100.f once gives the correctly rounded
// metres (rig_cm()), the same floats as the decimal literals would.
// Laid out by hand, a joint per line:
// clang-format off
inline constexpr signed char RIG_TABLE[JOINT_COUNT][4] = {
    // parent          x    y    z
    {(signed char)NO_JOINT, 0, 100, 0},   // J_ROOT: pelvis at 1.00 m
    {J_ROOT, 0, 12, 0},                   // J_SPINE
    {J_SPINE, 0, 35, 0},                  // J_CHEST 1.47
    {J_CHEST, 0, 25, 0},                  // J_NECK 1.72
    {J_NECK, 0, 10, 0},                   // J_HEAD 1.82 (top of the head near 2.0)
    {J_CHEST, 26, 18, 0},                 // J_SHOULDER_L 1.65
    {J_SHOULDER_L, 0, -30, 0},            // J_ELBOW_HELPER_L 1.35
    {J_ELBOW_HELPER_L, 0, 0, 0},          // J_ELBOW_L
    {J_ELBOW_L, 0, -28, 0},               // J_WRIST_L 1.07
    {J_CHEST, -26, 18, 0},                // J_SHOULDER_R
    {J_SHOULDER_R, 0, -30, 0},
    {J_ELBOW_HELPER_R, 0, 0, 0},
    {J_ELBOW_R, 0, -28, 0},
    {J_ROOT, 12, -5, 0},                  // J_HIP_L 0.95
    {J_HIP_L, 0, -42, 0},                 // J_KNEE_HELPER_L 0.53
    {J_KNEE_HELPER_L, 0, 0, 0},           // J_KNEE_L
    {J_KNEE_L, 0, -43, 0},                // J_ANKLE_L 0.10 (sole at 0)
    {J_ROOT, -12, -5, 0},                 // J_HIP_R
    {J_HIP_R, 0, -42, 0},
    {J_KNEE_HELPER_R, 0, 0, 0},
    {J_KNEE_R, 0, -43, 0},
    {(signed char)NO_JOINT, 0, 0, 0},     // J_CAMERA_PIVOT: world origin, animated
    {J_CAMERA_PIVOT, 0, 0, 0},            // J_CAMERA
};
// clang-format on

constexpr float rig_cm(int centimetres) { return centimetres / 100.f; }

// A joint: local transform relative to its parent, and its children as a linked list
// (first child, next sibling): the hierarchy is walked from the root down, no parent pointer.
struct Joint {
    glm::vec3 position;
    glm::quat rotation;
    unsigned char first_child, next_sibling;
};

// Fills joints[JOINT_COUNT] with the bind pose (identity rotations, positions below) and the
// child links. J_ROOT and J_CAMERA_PIVOT are the two roots.
void rig_bind_pose(Joint* joints);

// The parent of each joint (derived from the child links; for tools and tests).
int rig_parent(const Joint* joints, int joint);

// A joint's bind offset from its parent (metres): the limb lengths the walk's IK solves with.
glm::vec3 rig_bind_offset(int joint);
