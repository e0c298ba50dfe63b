// The robot's walk down the corridor (+z), generated at init from a few parameters (the story's
// `walk` lines, src/animation/story.txt): the feet follow planned plant positions (stance: fixed
// on the floor; swing: eased forward, lifted on a sine arc) and land on the tempo's beats; the
// pelvis moves at a constant speed between an eased start and stop, bobs once per step, sways
// over the stance foot, turns with the swinging leg and drops on its side; the torso turns
// against it (the arms swing with the shoulders, opposite to the legs), the head steadies the
// gaze. The legs are solved by two-bone IK in the pelvis' frame (hip pitch and roll, the knee
// bend split half and half between the knee helper and the knee, the foot kept level). Standing,
// the robot breathes. The story samples it into keyframes of the one animation.
#pragma once
#include "animation/animation.h"

struct Walk {
    float first_contact; // seconds: the first footfall (the left foot); then one per step
    int steps;           // steps, alternating, the left foot first; the last one closes the feet
    float step_time;     // seconds per step (1 / cadence): a whole number of beats
    float stride;        // metres a foot moves in a full swing (twice the step length)
    int keys_per_step;   // keyframe spacing of the animation: step_time / keys_per_step
    int swing_keys;      // swing duration in keyframe intervals (the rest is double support)
    float lift;          // swing foot's arc height, metres
    float pelvis_drop;   // the pelvis walks this much lower than in bind pose, metres
    float bob;           // its vertical bob, metres (highest at mid-stance)
    float arm_swing;     // shoulder pitch per radian of the same side's hip pitch (opposite sign)
    float prepare;       // seconds before the first lift: the weight shifts onto the right foot
    float sway;          // metres: the pelvis over the stance foot at mid-stance
    float twist;         // degrees: pelvis yaw with the swinging leg (the chest turns against it)
    float hip_drop;      // degrees: pelvis roll down on the swinging side
    float head_follow;   // share of the torso's turn the head keeps (the rest it steadies away)
    float breath;        // degrees: the chest's pitch breathing, once per 8 steps
};

// Times the walk covers: the weight starts shifting at walk_begin, stands still from walk_end.
float walk_begin(const Walk& walk);
float walk_end(const Walk& walk);
float walk_lift_time(const Walk& walk, int step);    // the swinging foot leaves the floor
float walk_contact_time(const Walk& walk, int step); // ... and lands: first_contact + step * T
float walk_speed(const Walk& walk);                  // steady pelvis speed, m/s
float walk_distance(const Walk& walk);               // where the pelvis stops (z)
float walk_root_z(const Walk& walk, float time);
// The keyframe spacing the walk needs (its stance intervals start and end on it).
float walk_key_step(const Walk& walk);

// The foot's planned ankle position (side 0 = left, 1 = right) and whether it is planted
// (stance) at `time`; stance intervals start and end exactly on keyframes.
glm::vec3 walk_ankle_target(const Walk& walk, int side, float time, bool* planted);

// Applies the walk to the keyframe pose `pose` for `time`: the pelvis, legs and feet are set,
// the torso, neck and arms get the walk's motion added to what the story gave them. Before
// walk_begin and after walk_end the robot stands (at z = 0, or at walk_distance) and breathes.
void walk_pose(const Walk& walk, float time, JointKey* pose);
