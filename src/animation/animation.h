// Skeletal animation (thesis 2.5, 3.4): keyframes (a time stamp and the pose of the whole
// skeleton), an `animation` (duration + keyframes) and the `animator` that interpolates the pose
// for a moment; forward kinematics down the joint tree and the skinning matrices (fig. 3.6).
#pragma once
#include "animation/rig.h"
#include "content/tempo.h"

// The animated part of a joint: its local transform relative to the parent.
struct JointPose {
    glm::vec3 position;
    glm::quat rotation;
};

// A joint in a keyframe: position, and the rotation as Euler angles (radians) applied as
// yaw (y), then pitch (x), then roll (z): euler_yxz(). Angles are unwrapped (they may leave
// [-pi, pi)), so a turn of any size between two keyframes is the turn the author wrote.
// Why angles and not quaternions: every joint of this rig turns about one or two axes (the
// pivot's yaw, the camera's pitch, hinges), and a curve per angle is C1 by construction and
// flat where the author holds, which is what the camera's eased moves need (issue 14).
struct JointKey {
    glm::vec3 position;
    glm::vec3 angles;
};

struct Keyframe {
    float time;
    JointKey pose[JOINT_COUNT];
};

// The whole intro is one animation. Keyframes are sorted by time, at least one; two keyframes
// at the same instant are a cut: the pose jumps there.
struct Animation {
    float duration;
    int keyframe_count;
    Keyframe* keyframes;
};

// ---- the animator ------------------------------------------------------------------------------
// Pose at `time` (clamped to the first / last keyframe): every position component and every
// angle by the monotone cubic Hermite curve over the neighbouring keyframes (animation_curve),
// the rotation then built from the angles (a quaternion, euler_yxz). The curves, and so the
// joints' linear and angular velocities, are continuous at every keyframe but a cut; at a cut
// the curves on either side are one-sided, and `time` exactly on it gives the pose after it.
void animation_sample(const Animation& animation, float time, JointPose* pose);
void animation_sample_keys(const Animation& animation, float time, JointKey* key);
JointPose joint_pose(const JointKey& key);

// One scalar curve: values v[0..3] at times t[0..3], segment t[1]..t[2] (t[0] == t[1] or
// t[3] == t[2] where there is no neighbour: an end or a cut). Cubic Hermite with Catmull-Rom
// tangents (finite differences over the neighbours, non-uniform spacing) limited so that the
// curve never overshoots its keyframe values: the tangent is zero at a hold or an extremum and
// at most 3x the smaller neighbouring secant (Fritsch-Carlson). A move between two holds thus
// eases in and out: its speed peaks at 1.5x the average in the middle.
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
// Authored keyframes (src/animation/story.txt, compiled by tools/storyc) are a byte stream; a
// keyframe lists only the joint components it sets:
//   keyframe: [time step, eighth notes] [entry count, | 0x80 for a cut] entries...
//   entry:    [joint id] [mask: bits 0-2 position x y z, bits 3-5 rotation x y z] one signed
//             byte per set bit: positions in ANIM_POSITION_UNIT metres, angles in 1/128 of pi.
// Each joint component is a track of its own: its points are the keyframes that set it, so a
// gesture of the head does not hold the camera (a keyframe of the whole pose would).
constexpr float ANIM_POSITION_UNIT = 0.05f;              // +-6.35 m from the anchor
constexpr float ANIM_TIME_UNIT = seconds_per_beat() / 2; // an eighth note (content/tempo.h)
const int ANIM_CHANNELS = 6;                             // position x y z, angle x y z
struct AnimationTrack {
    int count;
    float* times;  // seconds, sorted; two at one instant: a cut (the value jumps)
    float* values; // metres or radians (unwrapped: each within pi of the one before)
};
struct AnimationTracks {
    AnimationTrack channel[JOINT_COUNT][ANIM_CHANNELS];
    int cut_count;
    float* cut_times; // the instants of the stream's cuts
};
// Decodes `bytes` of `stream` into tracks (allocated here); returns the keyframe count. `start`
// is the pose a track holds before its first point (a cut there jumps from it).
int animation_decode(const signed char* stream, int bytes, const JointKey* start,
                     AnimationTracks& tracks);
void animation_tracks_free(AnimationTracks& tracks);
// A track's value at `time` (animation_curve over its points; `fallback` if it has none). At a
// cut's instant: the value after it, or with `before` the value it jumps from.
float animation_track_value(const AnimationTrack& track, float time, float fallback, bool before);
// Euler angles (radians) as a quaternion: yaw (y) * pitch (x) * roll (z).
glm::quat euler_yxz(glm::vec3 angles);
// The Euler angles of a rotation matrix (the inverse of euler_yxz, pitch within +-pi/2).
glm::vec3 euler_yxz_angles(const glm::mat3& rotation);
