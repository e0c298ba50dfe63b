// The timeline: everything that changes with time, evaluated for one instant.
#pragma once
#include <glm/glm.hpp>
#include "animation/rig.h"

const int LIGHT_MAX = 16;

struct StoryFrame {
    glm::vec3 eye;          // camera position
    glm::mat4 view;         // world to camera
    float fov_y;            // radians
    float light_intensity[LIGHT_MAX];
    glm::mat4 joints[JOINT_COUNT]; // skinning matrices: world from bind pose
};

float story_duration();
// `time` is clamped to [0, story_duration()].
void story_evaluate(float time, StoryFrame& frame);
