// The robot's walk down the corridor (+z), generated at init from a few parameters: the feet
// follow planned plant positions (stance: fixed on the floor; swing: eased forward, lifted on a
// sine arc), the pelvis moves at a constant speed between an eased start and stop and bobs once
// per step, the legs are solved by two-bone IK in the sagittal plane (knee bend split half and
// half between the knee helper and the knee), the arms swing opposite to the legs. The story
// samples it into keyframes of the one animation (walk_key_time).
#pragma once
#include "animation/animation.h"

struct Walk {
    float start;       // seconds: the first step lifts off (the pelvis lowers one step before)
    int steps;         // steps, alternating, the left foot first; the last one closes the feet
    float step_time;   // seconds per step (1 / cadence)
    float stride;      // metres a foot moves in a full swing (twice the step length)
    int keys_per_step; // keyframe spacing: step_time / keys_per_step
    int swing_keys;    // swing duration in keyframe intervals (the rest is double support)
    float lift;        // swing foot's arc height, metres
    float pelvis_drop; // the pelvis walks this much lower than in bind pose, metres
    float bob;         // its vertical bob, metres (highest at mid-stance)
    float arm_swing;   // shoulder pitch per radian of the same side's hip pitch (opposite sign)
};

// Times the walk covers: the pelvis starts lowering at walk_begin, stands still from walk_end.
float walk_begin(const Walk& walk);
float walk_end(const Walk& walk);
float walk_speed(const Walk& walk);    // steady pelvis speed, m/s
float walk_distance(const Walk& walk); // where the pelvis stops (z)
float walk_root_z(const Walk& walk, float time);
// Keyframes the walk contributes: from walk_begin to walk_end, step_time / keys_per_step apart.
int walk_key_count(const Walk& walk);
float walk_key_time(const Walk& walk, int key);

// The foot's planned ankle position (side 0 = left, 1 = right) and whether it is planted
// (stance) at `time`; stance intervals start and end exactly on keyframes.
glm::vec3 walk_ankle_target(const Walk& walk, int side, float time, bool* planted);

// Overwrites the walk's joints in `pose` (pelvis position, legs, arms) for `time`; outside
// [walk_begin, ...] the robot stands in bind pose (at the end: at walk_distance).
// Returns false (pose untouched) before walk_begin.
bool walk_pose(const Walk& walk, float time, JointPose* pose);
