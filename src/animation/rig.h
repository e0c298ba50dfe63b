// The robot's rig: joint ids and bind pose. Shared contract between content (which builds each
// body around its joint, skinned to it) and animation (which poses the joints over time).
// Scene units are metres; the robot stands on y = 0 facing +z, about 2 m tall.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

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

const unsigned char NO_JOINT = 0xFF;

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
