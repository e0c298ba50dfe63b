// The timeline: everything that changes with time, evaluated for one instant.
// The story (thesis 3.4) is one skeletal animation of the robot and the camera rig: the camera
// circles the robot rising from its feet to its head, moves into the robot's eyes, the corridor
// lights switch on one by one, the camera tilts down and the robot walks down the corridor (+z),
// the camera watches from above, slides down to the legs and circles them, returns to the
// robot's view; the end (no loop).
#pragma once
#include <glm/glm.hpp>
#include "animation/animation.h"
#include "animation/rig.h"
#include "content/lights.h"

struct StoryFrame {
    glm::vec3 eye;                    // camera position
    glm::mat4 view;                   // world to camera
    float fov_y;                      // radians
    float light_intensity[LIGHT_MAX]; // the light table's lights at this instant (LIGHT_COUNT)
    glm::mat4 joints[JOINT_COUNT];    // skinning matrices: world from bind pose
};

float story_duration();
// `time` is clamped to [0, story_duration()].
void story_evaluate(float time, StoryFrame& frame);

// ---- for intro-headless info, the tests and the goldens ------------------------------------
int story_keyframe_count();
// Bytes of the stored animation data: the quantised authored keyframes and the walk parameters.
int animation_data_bytes();
// The whole intro's animation (built on first use) and its pose at `time` (clamped).
const Animation& story_animation();
void story_pose(float time, JointPose* pose);

struct StoryBeat {
    const char* name;
    float time; // seconds
};
// The story's beats in time order; returns the count.
int story_beats(const StoryBeat** beats);

// The camera: the world matrix of J_CAMERA (looking down its local -z, y up). The pivot's
// keyframed position is relative to the robot's eyes (rig_eye(), carried along by the
// pelvis during the walk), so at offset zero the camera is exactly in the robot's view.
glm::mat4 story_camera_matrix(const glm::mat4* world);
const float STORY_FOV_Y = 1.0f;

struct Walk;
const Walk& story_walk();
