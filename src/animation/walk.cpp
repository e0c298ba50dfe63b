#include "animation/walk.h"
#include <math.h>

static const float PI = 3.14159265f, DEGREE = PI / 180;
// The leg's measures, from the rig (whole centimetres, see RIG_TABLE).
static constexpr int cm_x(int joint) { return RIG_TABLE[joint][1]; }
static constexpr int cm_y(int joint) { return RIG_TABLE[joint][2]; }
static const float THIGH = rig_cm(-(cm_y(J_KNEE_HELPER_L) + cm_y(J_KNEE_L))); // hip -> knee
static const float SHIN = rig_cm(-cm_y(J_ANKLE_L));                           // knee -> ankle
static const float HIP_X = rig_cm(cm_x(J_HIP_L)), HIP_Y = rig_cm(cm_y(J_HIP_L));
static const float PELVIS_Y = rig_cm(cm_y(J_ROOT));
// The ankle's height above the floor in bind pose (the sole stands on y = 0).
static const float ANKLE_Y =
    rig_cm(cm_y(J_ROOT) + cm_y(J_HIP_L) + cm_y(J_KNEE_HELPER_L) + cm_y(J_KNEE_L) + cm_y(J_ANKLE_L));

static float clamp01(float x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }
static float smooth(float x)
{
    x = clamp01(x);
    return x * x * (3 - 2 * x);
}

float walk_key_step(const Walk& w) { return w.step_time / w.keys_per_step; }
static float swing_time(const Walk& w) { return walk_key_step(w) * w.swing_keys; }
float walk_lift_time(const Walk& w, int step)
{
    return w.first_contact - swing_time(w) + step * w.step_time;
}
float walk_contact_time(const Walk& w, int step) { return w.first_contact + step * w.step_time; }
static float start_time(const Walk& w) { return walk_lift_time(w, 0); }
// The pelvis stops here; the weight settles over the following step.
static float stop_time(const Walk& w) { return start_time(w) + w.steps * w.step_time; }

float walk_begin(const Walk& w) { return start_time(w) - w.prepare; }
float walk_end(const Walk& w) { return stop_time(w) + w.step_time; }
float walk_speed(const Walk& w) { return w.stride / (2 * w.step_time); }
// Constant speed between a start and a stop that each ease the speed over one step.
float walk_distance(const Walk& w) { return walk_speed(w) * (w.steps - 1) * w.step_time; }

float walk_root_z(const Walk& w, float t)
{
    float T = w.step_time, v = walk_speed(w);
    float t0 = start_time(w), t1 = stop_time(w); // speed ramps: [t0, t0 + T], [t1 - T, t1]
    if (t <= t0) return 0;
    if (t >= t1) return walk_distance(w);
    if (t < t0 + T) { // integral of smoothstep: x^3 - x^4 / 2
        float x = (t - t0) / T;
        return v * T * (x * x * (x - 0.5f * x * x));
    }
    if (t > t1 - T) {
        float x = (t1 - t) / T;
        return walk_distance(w) - v * T * (x * x * (x - 0.5f * x * x));
    }
    return v * T * 0.5f + v * (t - t0 - T);
}

// Where a foot lands after the swing of `step`: under the pelvis at the middle of the stance
// that follows; the last swing of each foot closes to the final stand.
static float plant_z(const Walk& w, int step)
{
    if (step < 0) return 0;
    if (step + 2 >= w.steps) return walk_distance(w);
    float a = walk_contact_time(w, step), b = walk_lift_time(w, step + 2);
    return walk_root_z(w, 0.5f * (a + b));
}

glm::vec3 walk_ankle_target(const Walk& w, int side, float t, bool* planted)
{
    float x = side ? -HIP_X : HIP_X;
    // The last swing of this side that has started by `t`.
    int step = -1;
    for (int n = side; n < w.steps; n += 2)
        if (walk_lift_time(w, n) <= t) step = n;
    float z = plant_z(w, step), y = ANKLE_Y;
    bool down = true;
    if (step >= 0) {
        float u = (t - walk_lift_time(w, step)) / swing_time(w);
        if (u < 1) {
            z = plant_z(w, step - 2) + (z - plant_z(w, step - 2)) * smooth(u);
            // An arc that leaves and meets the floor at rest: the joints' curves have no kink
            // at lift-off and contact, so the keyframes between them do not slide the foot.
            y += w.lift * 0.5f * (1 - cosf(2 * PI * u));
            down = false;
        }
    }
    if (planted) *planted = down;
    return glm::vec3(x, y, z);
}

static float clamp1(float x) { return x > 1 ? 1 : (x < -1 ? -1 : x); }

// How far the pelvis is over the right (-1) or the left (+1) foot: a half cosine per step,
// extreme at each mid-swing (the stance foot carries the weight); it shifts onto the right foot
// over `prepare` before the first lift and settles back over the step after the last swing.
static float weight_side(const Walk& w, float t)
{
    float m0 = walk_lift_time(w, 0) + 0.5f * swing_time(w);
    float last = m0 + (w.steps - 1) * w.step_time;
    if (t < m0) return -smooth((t - walk_begin(w)) / (m0 - walk_begin(w)));
    float s = -cosf(PI * (t - m0) / w.step_time);
    return t > last ? s * (1 - smooth((t - last) / w.step_time)) : s;
}

void walk_pose(const Walk& w, float t, JointKey* pose)
{
    float T = w.step_time;
    float t0 = start_time(w), t1 = stop_time(w);
    // Weight of the walking stance: 0 standing, 1 walking (eased over the preparation and over
    // the step after the stop).
    float c = t < t0 ? smooth((t - walk_begin(w)) / w.prepare) : 1 - smooth((t - t1) / T);
    float m0 = t0 + 0.5f * swing_time(w);
    float side = weight_side(w, t); // -1 over the right foot .. +1 over the left
    // The pelvis: lower while walking, highest at mid-stance, over the stance foot, turned with
    // the swinging leg (its hip forward: the left swing turns it to -yaw), dropped on that side.
    float bob = cosf(2 * PI * (t - m0) / T);
    float yaw = -w.twist * DEGREE * c * sinf(PI * (t - m0) / T);
    float roll = w.hip_drop * DEGREE * side;
    glm::vec3 root(w.sway * side, PELVIS_Y - c * (w.pelvis_drop - w.bob * bob), walk_root_z(w, t));
    pose[J_ROOT].position = root;
    pose[J_ROOT].angles = glm::vec3(0, yaw, roll);
    glm::mat3 pelvis = glm::mat3_cast(euler_yxz(pose[J_ROOT].angles));

    // The torso turns against the pelvis (the chest ends up at -0.6 of its yaw) and stays
    // upright; the neck takes back what the head should not follow.
    pose[J_SPINE].angles += glm::vec3(0, -1.3f * yaw, -0.8f * roll);
    pose[J_CHEST].angles +=
        glm::vec3(w.breath * DEGREE * sinf(2 * PI * t / (8 * T)), -0.3f * yaw, 0);
    float steady = 1 - w.head_follow;
    pose[J_NECK].angles += glm::vec3(0, 0.6f * steady * yaw, -0.2f * steady * roll);

    for (int s = 0; s < 2; ++s) {
        float u = 0;
        bool planted;
        glm::vec3 ankle = walk_ankle_target(w, s, t, &planted);
        if (!planted) {
            int step = s;
            while (step + 2 < w.steps && walk_lift_time(w, step + 2) <= t) step += 2;
            u = (t - walk_lift_time(w, step)) / swing_time(w);
        }
        // Two bones in the pelvis' frame: the bend from the hip-ankle distance, then the hip's
        // pitch and roll that turn the bent leg's ankle onto the target (exact: the planted foot
        // does not slide however the pelvis turns).
        glm::vec3 hip = root + pelvis * glm::vec3(s ? -HIP_X : HIP_X, HIP_Y, 0);
        glm::vec3 target = glm::transpose(pelvis) * (ankle - hip);
        float length = glm::length(target);
        float d = length > THIGH + SHIN ? THIGH + SHIN : (length < 0.2f ? 0.2f : length);
        float inner = acosf(clamp1((THIGH * THIGH + SHIN * SHIN - d * d) / (2 * THIGH * SHIN)));
        float bend = PI - inner;
        glm::vec3 a = glm::vec3(0, -THIGH - SHIN * cosf(bend), -SHIN * sinf(bend)) / d;
        glm::vec3 to = target / length;
        float hip_roll = asinf(clamp1(-to.x / a.y));
        // The pitch turns (a.y cos roll, a.z) onto (to.y, to.z): their signed angle, within pi
        // (a difference of two atan2 could jump by a turn where the leg hangs straight down).
        float ay = a.y * cosf(hip_roll);
        float hip_pitch = atan2f(ay * to.z - a.z * to.y, ay * to.y + a.z * to.z);
        pose[rig_side(J_HIP_L, s)].angles = glm::vec3(hip_pitch, 0, hip_roll);
        pose[rig_side(J_KNEE_HELPER_L, s)].angles = glm::vec3(0.5f * bend, 0, 0); // half each
        pose[rig_side(J_KNEE_L, s)].angles = glm::vec3(0.5f * bend, 0, 0);
        // The foot level with the floor and pointing down the corridor; during the swing the
        // toe dips a little.
        glm::mat3 leg = pelvis * glm::mat3_cast(euler_yxz(glm::vec3(hip_pitch, 0, hip_roll))) *
                        glm::mat3_cast(euler_yxz(glm::vec3(bend, 0, 0)));
        glm::mat3 foot = glm::mat3_cast(euler_yxz(glm::vec3(0.25f * sinf(PI * u), 0, 0)));
        pose[rig_side(J_ANKLE_L, s)].angles = euler_yxz_angles(glm::transpose(leg) * foot);

        // The arm of this side swings against this side's leg; the elbow bends more forward.
        float arm = -w.arm_swing * c * hip_pitch;
        float elbow = -c * (0.2f + 0.35f * (arm < 0 ? -arm : 0));
        pose[rig_side(J_SHOULDER_L, s)].angles += glm::vec3(arm, 0, c * (s ? -0.06f : 0.06f));
        pose[rig_side(J_ELBOW_HELPER_L, s)].angles.x += 0.5f * elbow;
        pose[rig_side(J_ELBOW_L, s)].angles.x += 0.5f * elbow;
    }
}
