#include "animation/walk.h"
#include <math.h>

static const float PI = 3.14159265f;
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

static float smooth(float x)
{
    x = x < 0 ? 0 : (x > 1 ? 1 : x);
    return x * x * (3 - 2 * x);
}

static float key_step(const Walk& w) { return w.step_time / w.keys_per_step; }
static float swing_time(const Walk& w) { return key_step(w) * w.swing_keys; }
static float lift_time(const Walk& w, int step) { return w.start + step * w.step_time; }

float walk_begin(const Walk& w) { return w.start - w.step_time; }
float walk_end(const Walk& w) { return w.start + (w.steps + 1) * w.step_time; }
float walk_speed(const Walk& w) { return w.stride / (2 * w.step_time); }
// Constant speed between a start and a stop that each ease the speed over one step.
float walk_distance(const Walk& w) { return walk_speed(w) * (w.steps - 1) * w.step_time; }

float walk_root_z(const Walk& w, float t)
{
    float T = w.step_time, v = walk_speed(w);
    float t0 = w.start, t1 = w.start + w.steps * T; // speed ramps: [t0, t0 + T], [t1 - T, t1]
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
    float a = lift_time(w, step) + swing_time(w), b = lift_time(w, step + 2);
    return walk_root_z(w, 0.5f * (a + b));
}

int walk_key_count(const Walk& w) { return (w.steps + 2) * w.keys_per_step + 1; }

float walk_key_time(const Walk& w, int key) { return walk_begin(w) + key * key_step(w); }

glm::vec3 walk_ankle_target(const Walk& w, int side, float t, bool* planted)
{
    float x = side ? -HIP_X : HIP_X;
    // The last swing of this side that has started by `t`.
    int step = -1;
    for (int n = side; n < w.steps; n += 2)
        if (lift_time(w, n) <= t) step = n;
    float z = plant_z(w, step), y = ANKLE_Y;
    bool down = true;
    if (step >= 0) {
        float u = (t - lift_time(w, step)) / swing_time(w);
        if (u < 1) {
            z = plant_z(w, step - 2) + (z - plant_z(w, step - 2)) * smooth(u);
            y += w.lift * sinf(PI * u);
            down = false;
        }
    }
    if (planted) *planted = down;
    return glm::vec3(x, y, z);
}

static float clamp1(float x) { return x > 1 ? 1 : (x < -1 ? -1 : x); }

static glm::quat pitch(float a) { return glm::angleAxis(a, glm::vec3(1, 0, 0)); }

bool walk_pose(const Walk& w, float t, JointPose* pose)
{
    if (t < walk_begin(w)) return false;
    float T = w.step_time;
    float t1 = w.start + w.steps * T;
    // Weight of the walking stance: 0 standing, 1 walking (eased over the step before / after).
    float c = t < w.start ? smooth((t - walk_begin(w)) / T) : 1 - smooth((t - t1) / T);
    float bob = cosf(2 * PI * (t - w.start - 0.5f * swing_time(w)) / T);
    glm::vec3 root(0, PELVIS_Y - c * (w.pelvis_drop - w.bob * bob), walk_root_z(w, t));
    pose[J_ROOT].position = root;
    pose[J_ROOT].rotation = glm::quat(1, 0, 0, 0);

    for (int side = 0; side < 2; ++side) {
        float u = 0;
        bool planted;
        glm::vec3 ankle = walk_ankle_target(w, side, t, &planted);
        if (!planted) {
            int step = side;
            while (step + 2 < w.steps && lift_time(w, step + 2) <= t) step += 2;
            u = (t - lift_time(w, step)) / swing_time(w);
        }
        glm::vec3 hip = root + glm::vec3(side ? -HIP_X : HIP_X, HIP_Y, 0);
        float dy = ankle.y - hip.y, dz = ankle.z - hip.z;
        float d = sqrtf(dy * dy + dz * dz);
        if (d > THIGH + SHIN) d = THIGH + SHIN; // out of reach: the leg points at the target
        if (d < 0.2f) d = 0.2f;
        float phi = atan2f(dz, -dy);
        float alpha = acosf(clamp1((THIGH * THIGH + d * d - SHIN * SHIN) / (2 * THIGH * d)));
        float inner = acosf(clamp1((THIGH * THIGH + SHIN * SHIN - d * d) / (2 * THIGH * SHIN)));
        float bend = PI - inner;
        float hip_pitch = -(phi + alpha);
        pose[rig_side(J_HIP_L, side)].rotation = pitch(hip_pitch);
        pose[rig_side(J_KNEE_HELPER_L, side)].rotation =
            pitch(0.5f * bend); // the helper takes half
        pose[rig_side(J_KNEE_L, side)].rotation = pitch(0.5f * bend);
        // The foot stays level with the floor; during the swing the toe dips a little.
        pose[rig_side(J_ANKLE_L, side)].rotation =
            pitch(-(hip_pitch + bend) + 0.25f * sinf(PI * u));

        // The arm of this side swings against this side's leg; the elbow bends more forward.
        float arm = -w.arm_swing * hip_pitch;
        float elbow = -c * (0.2f + 0.35f * (arm < 0 ? -arm : 0));
        float out = side ? -0.06f : 0.06f; // away from the body
        pose[rig_side(J_SHOULDER_L, side)].rotation =
            pitch(arm) * glm::angleAxis(c * out, glm::vec3(0, 0, 1));
        pose[rig_side(J_ELBOW_HELPER_L, side)].rotation = pitch(0.5f * elbow);
        pose[rig_side(J_ELBOW_L, side)].rotation = pitch(0.5f * elbow);
    }
    return true;
}
