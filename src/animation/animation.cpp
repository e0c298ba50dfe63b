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

// Segment of `time` in a sorted array of `n` >= 2 times: times[lo] <= time < times[lo + 1]
// (`before`: times[lo] < time <= times[lo + 1]), clamped to [0, n - 2].
static_assert(sizeof(JointKey) == 6 * sizeof(float), "a JointKey is six floats: its channels");
static_assert(sizeof(Keyframe) % sizeof(float) == 0, "keyframe times are a float stride apart");

static int find_segment(const float* times, int stride, int n, float time, bool before)
{
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        float t = times[mid * stride];
        if (before ? t < time : t <= time)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

// Neighbours of segment lo: a cut (two equal times) ends the neighbourhood on its side.
static void neighbours(int lo, int n, const float* times, int stride, int* k)
{
    k[1] = lo, k[2] = lo + 1;
    k[0] = lo > 0 && times[(lo - 1) * stride] < times[lo * stride] ? lo - 1 : lo;
    k[3] = lo + 2 < n && times[(lo + 2) * stride] > times[(lo + 1) * stride] ? lo + 2 : lo + 1;
}

void animation_sample_keys(const Animation& animation, float time, JointKey* out)
{
    const Keyframe* keys = animation.keyframes;
    int n = animation.keyframe_count;
    if (time <= keys[0].time || n == 1) {
        memcpy(out, keys[0].pose, sizeof keys[0].pose);
        return;
    }
    if (time >= keys[n - 1].time) {
        memcpy(out, keys[n - 1].pose, sizeof keys[0].pose);
        return;
    }
    const int stride = sizeof(Keyframe) / sizeof(float);
    int k[4];
    neighbours(find_segment(&keys[0].time, stride, n, time, false), n, &keys[0].time, stride, k);
    float t[4];
    for (int i = 0; i < 4; ++i) t[i] = keys[k[i]].time;
    for (int j = 0; j < JOINT_COUNT; ++j)
        for (int c = 0; c < 2 * 3; ++c) {
            float v[4];
            for (int i = 0; i < 4; ++i) v[i] = (&keys[k[i]].pose[j].position.x)[c];
            (&out[j].position.x)[c] = animation_curve(t, v, time);
        }
}

JointPose joint_pose(const JointKey& key) { return {key.position, euler_yxz(key.angles)}; }

void animation_sample(const Animation& animation, float time, JointPose* pose)
{
    JointKey keys[JOINT_COUNT];
    animation_sample_keys(animation, time, keys);
    for (int j = 0; j < JOINT_COUNT; ++j) pose[j] = joint_pose(keys[j]);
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

glm::vec3 euler_yxz_angles(const glm::mat3& m)
{
    // R = Ry Rx Rz: column 2 is (sin y cos x, -sin x, cos y cos x); row 1 is
    // (cos x sin z, cos x cos z, -sin x).
    float s = -m[2][1];
    s = s > 1 ? 1 : (s < -1 ? -1 : s);
    return glm::vec3(asinf(s), atan2f(m[2][0], m[2][2]), atan2f(m[0][1], m[1][1]));
}

static int popcount6(int mask)
{
    int n = 0;
    for (int c = 0; c < 6; ++c) n += (mask >> c) & 1;
    return n;
}

int animation_decode(const signed char* stream, int bytes, const JointKey* start,
                     AnimationTracks& tracks)
{
    // Pass 1: count keyframes (every track has at most that many points) and cuts.
    int keys = 0, cuts = 0;
    for (int i = 0; i < bytes; ++keys) {
        int entries = (unsigned char)stream[i + 1];
        cuts += entries >> 7;
        i += 2;
        for (int e = 0; e < (entries & 0x7F); ++e) i += 2 + popcount6((unsigned char)stream[i + 1]);
    }
    memset(&tracks, 0, sizeof tracks);
    tracks.cut_times = new float[cuts + 1];
    for (int j = 0; j < JOINT_COUNT; ++j)
        for (int c = 0; c < ANIM_CHANNELS; ++c) {
            tracks.channel[j][c].times = new float[2 * keys]; // a cut adds two points
            tracks.channel[j][c].values = new float[2 * keys];
        }
    // Pass 2: each set component adds a point to its track; angles unwrapped to the nearest
    // turn from the track's previous point. A cut adds the value held up to it (the track's
    // last, or the start pose's) and the value it jumps to, both at its instant.
    const signed char* s = stream;
    float time = 0;
    for (int k = 0; k < keys; ++k) {
        time += (unsigned char)*s++ * ANIM_TIME_UNIT;
        int entries = (unsigned char)*s++;
        bool cut = entries & 0x80;
        if (cut) tracks.cut_times[tracks.cut_count++] = time;
        for (int e = 0; e < (entries & 0x7F); ++e) {
            int j = (unsigned char)*s++;
            int mask = (unsigned char)*s++;
            for (int c = 0; c < ANIM_CHANNELS; ++c)
                if (mask & (1 << c)) {
                    AnimationTrack& track = tracks.channel[j][c];
                    float v = *s++ * (c < 3 ? ANIM_POSITION_UNIT : 3.14159265f / 128);
                    if (cut && !(track.count && track.times[track.count - 1] == time)) {
                        track.times[track.count] = time;
                        track.values[track.count] =
                            track.count ? track.values[track.count - 1] : (&start[j].position.x)[c];
                        ++track.count;
                    }
                    if (c >= 3 && track.count) {
                        float last = track.values[track.count - 1];
                        v += 6.28318531f * floorf((last - v) / 6.28318531f + 0.5f);
                    }
                    track.times[track.count] = time;
                    track.values[track.count++] = v;
                }
        }
    }
    return keys;
}

void animation_tracks_free(AnimationTracks& tracks)
{
    for (int j = 0; j < JOINT_COUNT; ++j)
        for (int c = 0; c < ANIM_CHANNELS; ++c) {
            delete[] tracks.channel[j][c].times;
            delete[] tracks.channel[j][c].values;
        }
    delete[] tracks.cut_times;
    memset(&tracks, 0, sizeof tracks);
}

float animation_track_value(const AnimationTrack& track, float time, float fallback, bool before)
{
    int n = track.count;
    if (!n) return fallback;
    const float* times = track.times;
    if (time < times[0] || (before && time == times[0])) return track.values[0];
    if (time > times[n - 1] || (!before && time == times[n - 1]) || n == 1)
        return track.values[n - 1];
    int k[4];
    neighbours(find_segment(times, 1, n, time, before), n, times, 1, k);
    float t[4], v[4];
    for (int i = 0; i < 4; ++i) t[i] = times[k[i]], v[i] = track.values[k[i]];
    return animation_curve(t, v, time);
}
