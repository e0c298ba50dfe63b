// Skeletal animation (thesis 2.5, 3.4): keyframes (a time stamp and the pose of the whole
// skeleton), an `animation` (duration + keyframes) and the `animator` that interpolates the pose
// for a moment; forward kinematics down the joint tree and the skinning matrices (fig. 3.6).
#pragma once
#include "animation/rig.h"

// The animated part of a joint: its local transform relative to the parent.
struct JointPose {
    glm::vec3 position;
    glm::quat rotation;
};

struct Keyframe {
    float time;
    JointPose pose[JOINT_COUNT];
};

// The whole intro is one animation. Keyframes are sorted by time, at least one.
struct Animation {
    float duration;
    int keyframe_count;
    Keyframe* keyframes;
};

// ---- the animator ------------------------------------------------------------------------------
// Pose at `time` (clamped to the first / last keyframe): rotations by slerp between the two
// neighbouring keyframes (shortest arc, renormalised); positions by a monotone cubic Hermite
// curve: Catmull-Rom tangents (finite differences over the neighbouring keyframes, non-uniform
// spacing) limited per component so that a component never overshoots its keyframe values: the
// tangent is zero at a hold or an extremum and at most 3x the smaller neighbouring secant
// (Fritsch-Carlson). The curve and its first derivative are continuous at every keyframe.
void animation_sample(const Animation& animation, float time, JointPose* pose);

// One scalar of the position curve above (values v[0..3] at times t[0..3], segment t[1]..t[2];
// t[0] == t[1] or t[3] == t[2] at the ends). For tests and tools.
float animation_curve(const float* t, const float* v, float time);

// ---- the skeleton ------------------------------------------------------------------------------
// Local matrix of a joint: translate(position) * rotate(rotation).
glm::mat4 joint_local_matrix(const JointPose& pose);
// World matrices: local matrices multiplied down the hierarchy from each root (the child links
// of the bind pose `rig`), parent * child.
void rig_world_matrices(const Joint* rig, const JointPose* pose, glm::mat4* world);
// The bind pose as JointPose (positions and identity rotations of rig_bind_pose).
void rig_bind_joint_poses(JointPose* pose);
// Skinning matrices: world(pose) * inverse(world(bind)) (fig. 3.6: T * S). In bind pose every
// one is the identity.
void rig_skinning_matrices(const Joint* rig, const glm::mat4* world, glm::mat4* skinning);

// CPU reference of the vertex shader's skinning (shaders/scene.vert): sum of weight * matrix.
glm::vec3 skin_point(const glm::mat4* skinning, const unsigned char* joints, glm::vec3 weights,
                     glm::vec3 position);
glm::vec3 skin_direction(const glm::mat4* skinning, const unsigned char* joints, glm::vec3 weights,
                         glm::vec3 direction);

// ---- compact storage ---------------------------------------------------------------------------
// Authored keyframes are stored as a byte stream, each keyframe only with the joint components
// that change (the others hold their previous value):
//   keyframe: [time step, 1/4 s units] [entry count] entries...
//   entry:    [joint id] [mask: bits 0-2 position x y z, bits 3-5 rotation x y z] one signed
//             byte per set bit: positions in ANIM_POSITION_UNIT metres, rotation angles in
//             1/128 of pi (Euler, applied as y * x * z: yaw, then pitch, then roll).
// The first keyframe starts from `start` (usually the bind pose).
const float ANIM_POSITION_UNIT = 0.03f;
const float ANIM_TIME_UNIT = 0.25f;
// Decodes `count` keyframes into `out` (full poses); returns the bytes read.
int animation_decode(const signed char* stream, int count, const JointPose* start, Keyframe* out);
// Number of keyframes in a stream of `bytes` bytes.
int animation_count_keys(const signed char* stream, int bytes);
// Euler angles (radians) of the stream as a quaternion: yaw (y) * pitch (x) * roll (z).
glm::quat euler_yxz(glm::vec3 angles);
