#include "animation/rig.h"
#include <string.h>

// Parent and bind offset (relative to the parent) of every joint, in JointId order.
// Offsets in centimetres to keep the table in small integers.
static const signed char rig_table[JOINT_COUNT][4] = {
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

void rig_bind_pose(Joint* joints)
{
    memset(joints, 0xFF, sizeof(Joint) * JOINT_COUNT); // every child link = NO_JOINT
    // Walk backwards so each parent's child list ends up in id order.
    for (int j = JOINT_COUNT - 1; j >= 0; --j) {
        Joint& joint = joints[j];
        joint.position = glm::vec3(rig_table[j][1], rig_table[j][2], rig_table[j][3]) * 0.01f;
        joint.rotation = glm::quat(1, 0, 0, 0);
        unsigned char parent = (unsigned char)rig_table[j][0];
        if (parent != NO_JOINT) {
            joint.next_sibling = joints[parent].first_child;
            joints[parent].first_child = (unsigned char)j;
        }
    }
}

int rig_parent(const Joint* joints, int joint)
{
    for (int p = 0; p < JOINT_COUNT; ++p)
        for (int c = joints[p].first_child; c != NO_JOINT; c = joints[c].next_sibling)
            if (c == joint) return p;
    return -1;
}
