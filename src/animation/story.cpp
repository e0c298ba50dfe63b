// The story's timeline: authored keyframes (quantised, only what changes) for the camera rig and
// the robot's idle gestures, the procedural walk, and the lights. At first use both are merged
// into the one animation: a keyframe at every authored time and every walk key, each holding the
// whole skeleton's pose.
#include "animation/story.h"
#include "animation/walk.h"
#include "content/lights.h"
#include <string.h>

namespace {

// ---- the authored keyframes ------------------------------------------------------------------
// KEY(seconds since the previous keyframe, entries); entry: joint, component mask, values.
#define KEY(dt, n) (signed char)((dt) / ANIM_TIME_UNIT + 0.5f), n
#define QUANT(v)   (signed char)((v) >= 0 ? (v) + 0.5f : (v)-0.5f)
#define P(m)       QUANT((m) / ANIM_POSITION_UNIT)
#define A(deg)     QUANT((deg)*128.f / 180.f) // -180 <= deg < 180
enum { PX = 1, PY = 2, PZ = 4, RX = 8, RY = 16, RZ = 32 };
// The camera rig: the pivot (position relative to the robot's eyes, yaw), the camera on it
// (height and distance from the pivot in the pivot's frame, pitch). Yaw 0: the camera in front of
// the robot looking back at it (-z); yaw -180: behind, looking down the corridor (+z).
#define PIVOT(y, z, yaw) J_CAMERA_PIVOT, PY | PZ | RY, P(y), P(z), A(yaw)
#define CAM(h, r, pitch) J_CAMERA, PY | PZ | RX, P(h), P(r), A(pitch)
#define PIVOT_YAW(yaw)   J_CAMERA_PIVOT, RY, A(yaw)
// The pivot rides on the robot's eyes: an orbit centre at world height y is pivot y = y - EYE_Y.
#define EYE_Y RIG_EYE_Y
#define EYE_Z RIG_EYE_Z

// Laid out by hand, a keyframe per line:
// clang-format off
const signed char authored[] = {
    // Orbit: 405 degrees around the robot, the centre rising from its feet to its head.
    KEY(0, 2), PIVOT(0.30f - EYE_Y, -EYE_Z, -45), CAM(0.15f, 2.4f, -4),
    KEY(2, 2), PIVOT(0.45f - EYE_Y, -EYE_Z, 6), CAM(0.17f, 2.35f, -4),
    KEY(2, 3), PIVOT(0.62f - EYE_Y, -EYE_Z, 56), CAM(0.2f, 2.3f, -5), J_HEAD, RY, A(20),
    KEY(2, 5), PIVOT(0.80f - EYE_Y, -EYE_Z, 107), CAM(0.22f, 2.2f, -6),
        J_SHOULDER_L, RX, A(-25), J_ELBOW_HELPER_L, RX, A(-30), J_ELBOW_L, RX, A(-30),
    KEY(2, 3), PIVOT(1.0f - EYE_Y, -EYE_Z, 158), CAM(0.25f, 2.1f, -7), J_HEAD, RX | RY, A(-12), A(-25),
    KEY(2, 5), PIVOT(1.2f - EYE_Y, -EYE_Z, -152), CAM(0.27f, 2.0f, -8),
        J_SHOULDER_L, RX, A(-10), J_ELBOW_HELPER_L, RX, A(-10), J_ELBOW_L, RX, A(-10),
    KEY(2, 3), PIVOT(1.4f - EYE_Y, -EYE_Z, -101), CAM(0.3f, 1.95f, -9), J_HEAD, RX | RY, A(0), A(0),
    KEY(2, 5), PIVOT(1.58f - EYE_Y, -EYE_Z, -51), CAM(0.33f, 1.85f, -10),
        J_SHOULDER_L, RX, A(0), J_ELBOW_HELPER_L, RX, A(0), J_ELBOW_L, RX, A(0),
    KEY(2, 2), PIVOT(1.75f - EYE_Y, -EYE_Z, 0), CAM(0.35f, 1.7f, -10),
    // Into the robot's eyes: around to its back, then forward into the head.
    KEY(1.5f, 2), PIVOT(-0.06f, -0.06f, 90), CAM(0.25f, 1.1f, -8),
    KEY(1.5f, 2), PIVOT(0, 0, -180), CAM(0.12f, 0.5f, -4),
    KEY(1.25f, 1), CAM(0.03f, 0.3f, -1), // just behind the head: through it quickly
    KEY(0.75f, 1), CAM(0, 0, 0),
    // The robot's view while the corridor lights switch on; then it tilts down, the walk starts.
    KEY(14, 0),
    KEY(2.5f, 1), J_CAMERA, RX, A(-75), // it looks down at itself
    KEY(1.5f, 0),
    // Up and back: the walk seen from above.
    KEY(3, 2), J_CAMERA_PIVOT, PY, P(0.45f), CAM(0, 1.5f, -35),
    KEY(7, 0),
    // Down to the legs, and once around them.
    KEY(3.5f, 2), J_CAMERA_PIVOT, PY | PZ, P(0.45f - EYE_Y), P(-EYE_Z), CAM(0.05f, 1.0f, -8),
    KEY(1.5f, 0),
    KEY(1.5f, 1), PIVOT_YAW(-160),
    KEY(1.5f, 1), PIVOT_YAW(-109),
    KEY(1.5f, 1), PIVOT_YAW(-38),
    KEY(1.5f, 1), PIVOT_YAW(38),
    KEY(1.5f, 1), PIVOT_YAW(109),
    KEY(1.5f, 1), PIVOT_YAW(160),
    KEY(1.5f, 1), PIVOT_YAW(-180),
    // Back up into the robot's view until the end.
    KEY(2.5f, 2), PIVOT(-0.4f, -0.05f, -180), CAM(0.1f, 0.6f, -5),
    KEY(2.5f, 2), PIVOT(0, 0, -180), CAM(0, 0, 0),
    KEY(10.5f, 0),
};
// clang-format on

// The walk: starts at 36 s, 67 steps of 0.6 s (100 steps a minute), a foot travels 0.9 m per
// swing (0.75 m/s), keys every 0.1 s, swings of 0.4 s.
const Walk WALK = {36.f, 67, 0.6f, 0.9f, 6, 4, 0.12f, 0.085f, 0.015f, 0.8f};

const float DURATION = 80.f;

const StoryBeat beats[] = {
    {"orbit_low", 2.f},       {"orbit_high", 14.f},      {"robot_view_dark", 22.f},
    {"robot_view_lit", 34.f}, {"walk_tilt_down", 38.5f}, {"walk_from_above", 46.f},
    {"legs_orbit", 57.5f},    {"final_view", 79.f},
};

Animation story; // zero until built (POD: no constructor runs)

void build()
{
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    const int AUTHORED_KEYS = animation_count_keys(authored, sizeof authored);
    Animation track;
    track.duration = DURATION;
    track.keyframe_count = AUTHORED_KEYS;
    track.keyframes = new Keyframe[AUTHORED_KEYS];
    animation_decode(authored, AUTHORED_KEYS, bind, track.keyframes);

    // Merge the authored times and the walk's keys (both sorted); near coincidences are one key.
    int walk_keys = walk_key_count(WALK);
    float* times = new float[AUTHORED_KEYS + walk_keys];
    int n = 0, a = 0, w = 0;
    while (a < AUTHORED_KEYS || w < walk_keys) {
        float ta = a < AUTHORED_KEYS ? track.keyframes[a].time : 1e9f;
        float tw = w < walk_keys ? walk_key_time(WALK, w) : 1e9f;
        float t = ta < tw ? ta : tw;
        if (ta - t < 1e-3f) ++a;
        if (tw - t < 1e-3f) ++w;
        times[n++] = t;
    }

    glm::vec3 eye = rig_eye();
    story.duration = DURATION;
    story.keyframe_count = n;
    story.keyframes = new Keyframe[n];
    for (int k = 0; k < n; ++k) {
        Keyframe& key = story.keyframes[k];
        key.time = times[k];
        animation_sample(track, key.time, key.pose);
        walk_pose(WALK, key.time, key.pose);
        // The camera pivot rides along with the robot's eyes.
        key.pose[J_CAMERA_PIVOT].position +=
            eye + key.pose[J_ROOT].position - bind[J_ROOT].position;
    }
    delete[] times;
    delete[] track.keyframes;
}

} // namespace

const Animation& story_animation()
{
    if (!story.keyframes) build();
    return story;
}

float story_duration() { return DURATION; }
int story_keyframe_count() { return story_animation().keyframe_count; }
int animation_data_bytes() { return int(sizeof authored + sizeof WALK); }
const Walk& story_walk() { return WALK; }

int story_beats(const StoryBeat** out)
{
    *out = beats;
    return int(sizeof beats / sizeof beats[0]);
}

void story_pose(float time, JointPose* pose)
{
    if (time < 0) time = 0;
    if (time > DURATION) time = DURATION;
    animation_sample(story_animation(), time, pose);
}

glm::mat4 story_camera_matrix(const glm::mat4* world) { return world[J_CAMERA]; }

void story_evaluate(float time, StoryFrame& frame)
{
    memset(&frame, 0, sizeof frame);
    if (time < 0) time = 0;
    if (time > DURATION) time = DURATION;
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    story_pose(time, pose);
    glm::mat4 world[JOINT_COUNT];
    rig_world_matrices(rig, pose, world);
    rig_skinning_matrices(rig, world, frame.joints);

    // The camera: translation and rotation out of the camera joint's world matrix.
    glm::mat4 camera = story_camera_matrix(world);
    frame.eye = glm::vec3(camera[3]);
    glm::mat3 rotation = glm::mat3(camera);
    glm::mat3 inverse_rotation = glm::transpose(rotation); // rigid: inverse = transpose
    frame.view = glm::mat4(inverse_rotation);
    frame.view[3] = glm::vec4(-(inverse_rotation * frame.eye), 1);
    frame.fov_y = STORY_FOV_Y;

    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) frame.light_intensity[i] = light_level(lights[i], time);
}
