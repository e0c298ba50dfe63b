#include "animation/animation.h"
#include <math.h>
#include <string.h>

// ---- the animator ------------------------------------------------------------------------------
// Tangent at the middle of three values (times ta < tb < tc, any of the outer ones may coincide
// with tb at the ends of the animation).
static float curve_tangent(float ta, float a, float tb, float b, float tc, float c)
{
    float left = tb > ta ? (b - a) / (tb - ta) : 0;
    float right = tc > tb ? (c - b) / (tc - tb) : 0;
    if (tb <= ta) left = right; // an end: one-sided
    if (tc <= tb) right = left;
    if (left * right <= 0) return 0; // hold or extremum: flat
    float m = (c - a) / (tc - ta);
    float limit = 3 * (fabsf(left) < fabsf(right) ? fabsf(left) : fabsf(right));
    return fabsf(m) > limit ? (m > 0 ? limit : -limit) : m;
}

float animation_curve(const float* t, const float* v, float time)
{
    float h = t[2] - t[1];
    if (h <= 0) return v[1];
    float m1 = curve_tangent(t[0], v[0], t[1], v[1], t[2], v[2]) * h;
    float m2 = curve_tangent(t[1], v[1], t[2], v[2], t[3], v[3]) * h;
    float u = (time - t[1]) / h;
    float u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * v[1] + (u3 - 2 * u2 + u) * m1 + (-2 * u3 + 3 * u2) * v[2] +
           (u3 - u2) * m2;
}

void animation_sample(const Animation& animation, float time, JointPose* pose)
{
    const Keyframe* keys = animation.keyframes;
    int n = animation.keyframe_count;
    if (time <= keys[0].time || n == 1) {
        memcpy(pose, keys[0].pose, sizeof keys[0].pose);
        return;
    }
    if (time >= keys[n - 1].time) {
        memcpy(pose, keys[n - 1].pose, sizeof keys[0].pose);
        return;
    }
    // Binary search for the segment: keys[i].time <= time < keys[i + 1].time.
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (keys[mid].time <= time)
            lo = mid;
        else
            hi = mid;
    }
    const Keyframe* k[4] = {&keys[lo > 0 ? lo - 1 : 0], &keys[lo], &keys[lo + 1],
                            &keys[lo + 2 < n ? lo + 2 : n - 1]};
    float t[4] = {k[0]->time, k[1]->time, k[2]->time, k[3]->time};
    float u = (time - t[1]) / (t[2] - t[1]);
    for (int j = 0; j < JOINT_COUNT; ++j) {
        for (int c = 0; c < 3; ++c) {
            float v[4] = {k[0]->pose[j].position[c], k[1]->pose[j].position[c],
                          k[2]->pose[j].position[c], k[3]->pose[j].position[c]};
            pose[j].position[c] = animation_curve(t, v, time);
        }
        // glm::slerp takes the shorter arc (it negates one end when the dot product is < 0).
        pose[j].rotation =
            glm::normalize(glm::slerp(k[1]->pose[j].rotation, k[2]->pose[j].rotation, u));
    }
}

// ---- the skeleton ------------------------------------------------------------------------------
glm::mat4 joint_local_matrix(const JointPose& pose)
{
    glm::mat4 m = glm::mat4_cast(pose.rotation);
    m[3] = glm::vec4(pose.position, 1);
    return m;
}

static void world_down(const Joint* rig, const JointPose* pose, int joint, const glm::mat4& parent,
                       glm::mat4* world)
{
    for (int j = joint; j != NO_JOINT; j = rig[j].next_sibling) {
        world[j] = parent * joint_local_matrix(pose[j]);
        if (rig[j].first_child != NO_JOINT)
            world_down(rig, pose, rig[j].first_child, world[j], world);
    }
}

void rig_world_matrices(const Joint* rig, const JointPose* pose, glm::mat4* world)
{
    world_down(rig, pose, J_ROOT, glm::mat4(1), world);
    world_down(rig, pose, J_CAMERA_PIVOT, glm::mat4(1), world);
}

void rig_bind_joint_poses(JointPose* pose)
{
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    for (int j = 0; j < JOINT_COUNT; ++j) {
        pose[j].position = rig[j].position;
        pose[j].rotation = rig[j].rotation;
    }
}

void rig_skinning_matrices(const Joint* rig, const glm::mat4* world, glm::mat4* skinning)
{
    // Bind rotations are identity (rig_bind_pose): the bind world matrix is a translation by the
    // joint's bind position p (the offsets summed up the tree), its inverse S = translate(-p),
    // and world * S only moves the translation column: T[3] - mat3(T) * p.
    JointPose bind[JOINT_COUNT];
    for (int j = 0; j < JOINT_COUNT; ++j) {
        bind[j].position = rig[j].position;
        bind[j].rotation = rig[j].rotation;
    }
    glm::mat4 bind_world[JOINT_COUNT];
    rig_world_matrices(rig, bind, bind_world);
    for (int j = 0; j < JOINT_COUNT; ++j) {
        skinning[j] = world[j];
        skinning[j][3] -= world[j] * glm::vec4(glm::vec3(bind_world[j][3]), 0);
    }
}

glm::vec3 skin_point(const glm::mat4* skinning, const unsigned char* joints, glm::vec3 weights,
                     glm::vec3 position)
{
    glm::mat4 m = skinning[joints[0]] * weights.x + skinning[joints[1]] * weights.y +
                  skinning[joints[2]] * weights.z;
    return glm::vec3(m * glm::vec4(position, 1));
}

glm::vec3 skin_direction(const glm::mat4* skinning, const unsigned char* joints, glm::vec3 weights,
                         glm::vec3 direction)
{
    glm::mat4 m = skinning[joints[0]] * weights.x + skinning[joints[1]] * weights.y +
                  skinning[joints[2]] * weights.z;
    return glm::mat3(m) * direction;
}

// ---- compact storage ---------------------------------------------------------------------------
glm::quat euler_yxz(glm::vec3 a)
{
    return glm::angleAxis(a.y, glm::vec3(0, 1, 0)) * glm::angleAxis(a.x, glm::vec3(1, 0, 0)) *
           glm::angleAxis(a.z, glm::vec3(0, 0, 1));
}

static int popcount6(int mask)
{
    int n = 0;
    for (int c = 0; c < 6; ++c) n += (mask >> c) & 1;
    return n;
}

int animation_count_keys(const signed char* stream, int bytes)
{
    int count = 0;
    for (int i = 0; i < bytes; ++count) {
        int entries = (unsigned char)stream[i + 1];
        i += 2;
        for (int e = 0; e < entries; ++e) i += 2 + popcount6((unsigned char)stream[i + 1]);
    }
    return count;
}

int animation_decode(const signed char* stream, int count, const JointPose* start, Keyframe* out)
{
    const signed char* s = stream;
    glm::vec3 position[JOINT_COUNT], angles[JOINT_COUNT];
    for (int j = 0; j < JOINT_COUNT; ++j) {
        position[j] = start[j].position;
        angles[j] = glm::vec3(0);
    }
    float time = 0;
    for (int k = 0; k < count; ++k) {
        time += (unsigned char)*s++ * ANIM_TIME_UNIT;
        int entries = (unsigned char)*s++;
        for (int e = 0; e < entries; ++e) {
            int j = (unsigned char)*s++;
            int mask = (unsigned char)*s++;
            for (int c = 0; c < 6; ++c)
                if (mask & (1 << c)) {
                    if (c < 3)
                        position[j][c] = *s++ * ANIM_POSITION_UNIT;
                    else
                        angles[j][c - 3] = *s++ * (3.14159265f / 128);
                }
        }
        Keyframe& key = out[k];
        key.time = time;
        for (int j = 0; j < JOINT_COUNT; ++j) {
            key.pose[j].position = position[j];
            key.pose[j].rotation = euler_yxz(angles[j]);
        }
    }
    return int(s - stream);
}
