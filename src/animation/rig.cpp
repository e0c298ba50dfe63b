#include "animation/rig.h"
#include <string.h>

glm::vec3 rig_bind_offset(int j)
{
    return glm::vec3(RIG_TABLE[j][1], RIG_TABLE[j][2], RIG_TABLE[j][3]) * 0.01f;
}

void rig_bind_pose(Joint* joints)
{
    memset(joints, 0xFF, sizeof(Joint) * JOINT_COUNT); // every child link = NO_JOINT
    // Walk backwards so each parent's child list ends up in id order.
    for (int j = JOINT_COUNT - 1; j >= 0; --j) {
        Joint& joint = joints[j];
        joint.position = rig_bind_offset(j);
        joint.rotation = glm::quat(1, 0, 0, 0);
        unsigned char parent = (unsigned char)RIG_TABLE[j][0];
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
