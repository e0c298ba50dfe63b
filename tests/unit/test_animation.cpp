// Skeletal animation, the camera rig, the walk and the story timeline (issues 5, 14).
#include "animation/animation.h"
#include "animation/story.h"
#include "animation/walk.h"
#include "content/content.h"
#include "core/intro.h"
#include <gtest/gtest.h>
#include <math.h>
#include <string.h>

namespace {

// Tolerances (stated in the report and in the tests' messages).
const float BIND_TOLERANCE = 1e-5f;      // skinned bind pose vs rest position, metres
const float CONTINUITY_EPSILON = 1e-3f;  // seconds either side of a keyframe
const float CONTINUITY_POSITION = 1e-2f; // metres a joint (world) may move within 2 epsilon
                                         // (5 m/s; the swinging foot peaks near 3.4 m/s)
const float CONTINUITY_ANGLE = 0.02f;    // radians a joint (world) may turn within 2 epsilon
                                         // (10 rad/s; the swinging knee peaks near 5 rad/s at
                                         // a step per beat; a cut's jump is far larger)
const float FOOT_SLIDE = 0.005f;         // metres a planted ankle may move over its stance
const float FOOT_FLOOR = 0.01f;          // metres a planted ankle may sit off its height

unsigned lcg(unsigned& s) { return s = s * 1664525u + 1013904223u; }
float rnd(unsigned& s) { return (lcg(s) >> 8) * (1.f / 16777216.f); }

void world_at(float time, glm::mat4* world)
{
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    story_pose(time, pose);
    rig_world_matrices(rig, pose, world);
}

float angle_between(const glm::mat4& a, const glm::mat4& b)
{
    glm::quat qa = glm::quat_cast(glm::mat3(a)), qb = glm::quat_cast(glm::mat3(b));
    float d = fabsf(glm::dot(qa, qb));
    return 2 * acosf(d > 1 ? 1 : d);
}

// A synthetic skinned mesh: random points around the skeleton, random joints and weights.
Mesh synthetic_mesh(int count)
{
    Mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    unsigned s = 12345;
    for (int i = 0; i < count; ++i) {
        Vertex v;
        memset(&v, 0, sizeof v);
        v.position = glm::vec3(rnd(s) - 0.5f, 2 * rnd(s), rnd(s) - 0.5f);
        v.normal = glm::normalize(glm::vec3(rnd(s) - 0.5f, rnd(s) - 0.5f, rnd(s) + 0.1f));
        v.tangent = glm::normalize(glm::cross(v.normal, glm::vec3(0, 1, 0)));
        float w0 = rnd(s), w1 = rnd(s) * (1 - w0);
        v.weights = glm::vec3(w0, w1, 1 - w0 - w1);
        for (int k = 0; k < 3; ++k) v.joints[k] = (unsigned char)(lcg(s) % J_CAMERA_PIVOT);
        mesh_add_vertex(mesh, v);
    }
    return mesh;
}

} // namespace

// ---- the skeleton --------------------------------------------------------------------------
TEST(AnimationRig, HierarchyHasHelpersAndCameraPair)
{
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    EXPECT_EQ(rig_parent(rig, J_ROOT), -1);
    EXPECT_EQ(rig_parent(rig, J_CAMERA_PIVOT), -1);
    EXPECT_EQ(rig_parent(rig, J_CAMERA), J_CAMERA_PIVOT); // the second a child of the first
    EXPECT_EQ(rig_parent(rig, J_ELBOW_L), J_ELBOW_HELPER_L);
    EXPECT_EQ(rig_parent(rig, J_ELBOW_HELPER_R), J_SHOULDER_R);
    EXPECT_EQ(rig_parent(rig, J_KNEE_R), J_KNEE_HELPER_R);
    EXPECT_EQ(rig_parent(rig, J_ANKLE_L), J_KNEE_L);
    // Every joint is reached exactly once from the two roots.
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    glm::mat4 world[JOINT_COUNT];
    for (int j = 0; j < JOINT_COUNT; ++j) world[j] = glm::mat4(0);
    rig_world_matrices(rig, bind, world);
    for (int j = 0; j < JOINT_COUNT; ++j) EXPECT_EQ(world[j][3][3], 1.f) << "joint " << j;
    // Bind world positions: sums of the offsets (pelvis 1.00 m, ankles 0.10 m).
    EXPECT_NEAR(world[J_ROOT][3].y, 1.0f, 1e-6f);
    EXPECT_NEAR(world[J_ANKLE_R][3].y, 0.10f, 1e-6f);
    EXPECT_NEAR(world[J_WRIST_L][3].x, 0.26f, 1e-6f);
}

TEST(AnimationRig, ForwardKinematicsMultipliesParentFirst)
{
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    rig_bind_joint_poses(pose);
    pose[J_HIP_L].rotation = glm::angleAxis(-0.5f, glm::vec3(1, 0, 0)); // thigh forward
    glm::mat4 world[JOINT_COUNT];
    rig_world_matrices(rig, pose, world);
    // The knee sits 0.42 m along the rotated thigh from the hip.
    glm::vec3 hip = glm::vec3(world[J_HIP_L][3]), knee = glm::vec3(world[J_KNEE_L][3]);
    EXPECT_NEAR(glm::length(knee - hip), 0.42f, 1e-5f);
    EXPECT_NEAR(knee.z - hip.z, 0.42f * sinf(0.5f), 1e-5f);
    EXPECT_NEAR(world[J_ANKLE_L][3].z, 0.85f * sinf(0.5f), 1e-5f);
    EXPECT_NEAR(world[J_ANKLE_R][3].z, 0, 1e-6f); // the other leg is untouched
}

TEST(AnimationSkinning, BindPoseGivesRestPositions)
{
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    glm::mat4 world[JOINT_COUNT], skinning[JOINT_COUNT];
    rig_world_matrices(rig, bind, world);
    rig_skinning_matrices(rig, world, skinning);
    Mesh meshes[2] = {synthetic_mesh(500)};
    memset(&meshes[1], 0, sizeof meshes[1]);
    content_build_robot(meshes[1]);
    ASSERT_GT(meshes[1].vertex_count, 100);
    for (int m = 0; m < 2; ++m) {
        for (int i = 0; i < meshes[m].vertex_count; ++i) {
            const Vertex& v = meshes[m].vertices[i];
            glm::vec3 p = skin_point(skinning, v.joints, v.weights, v.position);
            glm::vec3 n = skin_direction(skinning, v.joints, v.weights, v.normal);
            ASSERT_LT(glm::length(p - v.position), BIND_TOLERANCE)
                << "mesh " << m << " vertex " << i;
            ASSERT_LT(glm::length(n - v.normal), BIND_TOLERANCE) << "mesh " << m << " vertex " << i;
        }
        mesh_free(meshes[m]);
    }
}

TEST(AnimationSkinning, RobotWeightsSumToOneWithValidJoints)
{
    Mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    content_build_robot(mesh);
    ASSERT_GT(mesh.vertex_count, 100);
    int used[JOINT_COUNT] = {};
    for (int i = 0; i < mesh.vertex_count; ++i) {
        const Vertex& v = mesh.vertices[i];
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.f, 1e-5f) << "vertex " << i;
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(v.joints[k], J_CAMERA_PIVOT) << "vertex " << i << " (camera or invalid id)";
            EXPECT_GE(v.weights[k], 0.f) << "vertex " << i;
            if (v.weights[k] > 0) used[v.joints[k]] = 1;
        }
    }
    // Every body joint moves some of the robot, the bend helpers included.
    for (int j = 0; j < J_CAMERA_PIVOT; ++j)
        EXPECT_TRUE(used[j]) << "joint " << j << " skins nothing";
    mesh_free(mesh);
}

TEST(AnimationSkinning, BendRegionsDeformSmoothly)
{
    // Bend the left elbow 90 degrees, half in the helper: the skinned sleeve around the elbow
    // moves continuously with height (no vertex jumps away from its neighbours in height).
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    rig_bind_joint_poses(pose);
    const float bend = -1.5707963f;
    pose[J_ELBOW_HELPER_L].rotation = glm::angleAxis(0.5f * bend, glm::vec3(1, 0, 0));
    pose[J_ELBOW_L].rotation = glm::angleAxis(0.5f * bend, glm::vec3(1, 0, 0));
    glm::mat4 world[JOINT_COUNT], skinning[JOINT_COUNT];
    rig_world_matrices(rig, pose, world);
    rig_skinning_matrices(rig, world, skinning);
    // The forearm's world direction is turned by the full bend.
    glm::vec3 forearm = glm::vec3(world[J_WRIST_L][3] - world[J_ELBOW_L][3]);
    EXPECT_NEAR(forearm.z, 0.28f, 1e-5f);
    // Synthetic sleeve: points on the arm's axis from 8 cm above to 8 cm below the elbow,
    // weighted like the content does (upper / helper / lower).
    glm::vec3 previous;
    for (int i = 0; i <= 32; ++i) {
        float y = 1.43f - 0.16f * i / 32, t = (y - 1.35f) / 0.07f;
        t = t < -1 ? -1 : (t > 1 ? 1 : t);
        unsigned char ids[3] = {J_SHOULDER_L, J_ELBOW_HELPER_L, J_ELBOW_L};
        glm::vec3 w(t > 0 ? t : 0, 1 - fabsf(t), t < 0 ? -t : 0);
        glm::vec3 p = skin_point(skinning, ids, w, glm::vec3(0.26f, y, 0.05f));
        if (i) EXPECT_LT(glm::length(p - previous), 0.02f) << "sample " << i;
        previous = p;
    }
}

// ---- the animator --------------------------------------------------------------------------
TEST(AnimationCurve, InterpolatesHoldsAndDoesNotOvershoot)
{
    float t[4] = {0, 1, 2, 3};
    float linear[4] = {0, 1, 2, 3};
    for (float x = 1; x <= 2; x += 0.125f) EXPECT_NEAR(animation_curve(t, linear, x), x, 1e-6f);
    float hold[4] = {0, 1, 1, 5}; // a hold stays still
    for (float x = 1; x <= 2; x += 0.125f) EXPECT_NEAR(animation_curve(t, hold, x), 1, 1e-6f);
    float bump[4] = {0, 1, 3, 0}; // the peak at a keyframe: no overshoot above it
    for (float x = 1; x <= 2; x += 0.0625f) {
        float v = animation_curve(t, bump, x);
        EXPECT_GE(v, 1 - 1e-6f);
        EXPECT_LE(v, 3 + 1e-6f);
    }
    EXPECT_NEAR(animation_curve(t, bump, 1), 1, 1e-6f);
    EXPECT_NEAR(animation_curve(t, bump, 2), 3, 1e-6f);
}

TEST(AnimationCurve, EasesBetweenHoldsAndIsOneSidedAtCuts)
{
    // A move from a hold to a hold: zero speed at both ends, peak 1.5x the average midway.
    float t[4] = {-1, 0, 2, 3}, v[4] = {0, 0, 4, 4};
    float h = 1e-3f;
    EXPECT_NEAR((animation_curve(t, v, h) - animation_curve(t, v, 0)) / h, 0, 0.01f);
    EXPECT_NEAR((animation_curve(t, v, 2) - animation_curve(t, v, 2 - h)) / h, 0, 0.01f);
    EXPECT_NEAR((animation_curve(t, v, 1 + h) - animation_curve(t, v, 1 - h)) / (2 * h), 3, 0.01f);
    // Catmull-Rom speed through an evenly spaced key: the tangent is the neighbours' secant.
    float t2[4] = {0, 1, 2, 3}, v2[4] = {0, 1, 3, 4};
    EXPECT_NEAR((animation_curve(t2, v2, 1 + h) - animation_curve(t2, v2, 1)) / h, 1.5f, 0.01f);
}

TEST(AnimationDecode, TracksPerComponentAndCuts)
{
    // t 0: pivot x 0.3 (6 units), z -0.6, yaw 90; t 2 (8 eighths at 120 BPM): head pitch -45;
    // t 3: a cut: the pivot's x jumps to -0.5, its yaw untouched.
    const signed char stream[] = {
        0,   1, J_CAMERA_PIVOT,          1 | 4 | 16,     6, -12, 64, 8, 1, J_HEAD, 8,
        -32, 4, (signed char)(1 | 0x80), J_CAMERA_PIVOT, 1, -10,
    };
    ASSERT_FLOAT_EQ(ANIM_TIME_UNIT, 0.25f);
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    JointKey start[JOINT_COUNT];
    for (int j = 0; j < JOINT_COUNT; ++j) start[j] = {bind[j].position, glm::vec3(0)};
    AnimationTracks tracks;
    EXPECT_EQ(animation_decode(stream, sizeof stream, start, tracks), 3);
    ASSERT_EQ(tracks.cut_count, 1);
    EXPECT_FLOAT_EQ(tracks.cut_times[0], 3.f);
    const AnimationTrack& x = tracks.channel[J_CAMERA_PIVOT][0];
    ASSERT_EQ(x.count, 3); // 0.3 at 0, held 0.3 at the cut, -0.5 after it
    EXPECT_NEAR(animation_track_value(x, 1.5f, 0, false), 0.3f, 1e-6f);
    EXPECT_NEAR(animation_track_value(x, 3.f, 0, true), 0.3f, 1e-6f);
    EXPECT_NEAR(animation_track_value(x, 3.f, 0, false), -0.5f, 1e-6f);
    // The head's track does not hold the pivot's yaw, nor the pivot's the head's pitch: each
    // component has only its own points.
    EXPECT_EQ(tracks.channel[J_CAMERA_PIVOT][4].count, 1);
    EXPECT_NEAR(animation_track_value(tracks.channel[J_CAMERA_PIVOT][4], 2.f, 0, false),
                3.14159265f / 2, 1e-5f);
    EXPECT_NEAR(animation_track_value(tracks.channel[J_HEAD][3], 1.f, 0, false), -3.14159265f / 4,
                1e-5f);
    EXPECT_EQ(tracks.channel[J_HIP_L][0].count, 0); // never set: the caller's fallback
    EXPECT_EQ(animation_track_value(tracks.channel[J_HIP_L][0], 1.f, 0.12f, false), 0.12f);
    animation_tracks_free(tracks);
}

TEST(AnimationDecode, AnglesUnwrapToTheNearestTurn)
{
    // Yaw 170, then -170 (= 190): the decoder takes the 20 degree turn, not the 340 one.
    const signed char stream[] = {
        0, 1, J_CAMERA_PIVOT, 16, 121, // 170.2 degrees
        8, 1, J_CAMERA_PIVOT, 16, -121,
    };
    JointKey start[JOINT_COUNT] = {};
    AnimationTracks tracks;
    animation_decode(stream, sizeof stream, start, tracks);
    const AnimationTrack& yaw = tracks.channel[J_CAMERA_PIVOT][4];
    ASSERT_EQ(yaw.count, 2);
    EXPECT_NEAR(yaw.values[1] - yaw.values[0], 2 * (3.14159265f - 121 * 3.14159265f / 128), 1e-5f);
    animation_tracks_free(tracks);
}

TEST(AnimationDecode, EulerAnglesRoundTrip)
{
    unsigned s = 7;
    for (int i = 0; i < 200; ++i) {
        glm::vec3 a((rnd(s) - 0.5f) * 3, (rnd(s) - 0.5f) * 6, (rnd(s) - 0.5f) * 6);
        glm::mat3 m = glm::mat3_cast(euler_yxz(a));
        glm::mat3 back = glm::mat3_cast(euler_yxz(euler_yxz_angles(m)));
        for (int c = 0; c < 3; ++c) ASSERT_LT(glm::length(m[c] - back[c]), 1e-4f) << i;
    }
}

TEST(AnimationInterpolation, PoseContinuousAcrossEveryKeyframe)
{
    // Every joint's world position and orientation is continuous at every keyframe, but the
    // camera rig's at the story's cuts (where the picture jumps on purpose).
    const Animation& a = story_animation();
    const float* cuts;
    int cut_count = story_cuts(&cuts);
    ASSERT_GT(cut_count, 3);
    for (int k = 0; k < a.keyframe_count; ++k) {
        float t = a.keyframes[k].time;
        bool cut = false;
        for (int c = 0; c < cut_count; ++c) cut |= fabsf(cuts[c] - t) < 2 * CONTINUITY_EPSILON;
        glm::mat4 before[JOINT_COUNT], after[JOINT_COUNT];
        world_at(t - CONTINUITY_EPSILON, before);
        world_at(t + CONTINUITY_EPSILON, after);
        JointPose pose[JOINT_COUNT];
        story_pose(t + CONTINUITY_EPSILON, pose);
        for (int j = 0; j < JOINT_COUNT; ++j) {
            ASSERT_NEAR(glm::length(pose[j].rotation), 1.f, 1e-5f);
            if (cut && j >= J_CAMERA_PIVOT) continue;
            ASSERT_LT(glm::length(glm::vec3(after[j][3] - before[j][3])), CONTINUITY_POSITION)
                << "joint " << j << " at keyframe " << k << " (" << t << " s)";
            ASSERT_LT(angle_between(before[j], after[j]), CONTINUITY_ANGLE)
                << "joint " << j << " at keyframe " << k << " (" << t << " s)";
        }
    }
}

TEST(AnimationInterpolation, QuaternionsStayUnitBetweenKeyframes)
{
    for (float t = 0; t <= story_duration(); t += 0.037f) {
        JointPose pose[JOINT_COUNT];
        story_pose(t, pose);
        for (int j = 0; j < JOINT_COUNT; ++j)
            ASSERT_NEAR(glm::length(pose[j].rotation), 1.f, 1e-5f) << "joint " << j << " at " << t;
    }
}

// ---- the camera ----------------------------------------------------------------------------
TEST(AnimationCamera, ViewIsExtractedFromTheCameraOfTheView)
{
    for (float t = 0; t <= story_duration(); t += 0.73f) {
        StoryFrame frame;
        story_evaluate(t, frame);
        glm::mat4 world[JOINT_COUNT];
        world_at(t, world);
        glm::mat4 expected = story_camera_matrix(world, frame.direction.view);
        if (frame.direction.view != STORY_VIEW_EYES)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(expected[c], world[J_CAMERA][c]) << "at " << t;
        glm::mat4 camera = glm::inverse(frame.view);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                ASSERT_NEAR(camera[c][r], expected[c][r], 1e-4f) << "at " << t;
        ASSERT_LT(glm::length(frame.eye - glm::vec3(expected[3])), 1e-5f);
        ASSERT_GT(frame.fov_y, 0.3f);
    }
}

TEST(AnimationCamera, RobotViewSitsInTheRobotsEyes)
{
    // In the robot's view the camera is the eye point carried by the head joint, looking where
    // the face looks, and the head (not drawn) collapses to a point.
    glm::vec3 eye = rig_eye();
    glm::vec3 head_bind(0,
                        rig_cm(RIG_TABLE[J_ROOT][2] + RIG_TABLE[J_SPINE][2] +
                               RIG_TABLE[J_CHEST][2] + RIG_TABLE[J_NECK][2] + RIG_TABLE[J_HEAD][2]),
                        0);
    int views = 0;
    for (float t = 0; t <= story_duration(); t += 0.25f) {
        StoryFrame frame;
        story_evaluate(t, frame);
        if (frame.direction.view != STORY_VIEW_EYES) continue;
        ++views;
        glm::mat4 world[JOINT_COUNT];
        world_at(t, world);
        glm::vec3 robot_eye = glm::vec3(world[J_HEAD] * glm::vec4(eye - head_bind, 1));
        EXPECT_LT(glm::length(frame.eye - robot_eye), 1e-3f) << "at " << t;
        glm::vec3 forward = -glm::vec3(glm::inverse(frame.view)[2]);
        glm::vec3 face = glm::mat3(world[J_HEAD]) * glm::vec3(0, 0, 1);
        EXPECT_GT(glm::dot(forward, face), 0.9999f) << "at " << t;
        EXPECT_GT(forward.z, 0.5f) << "at " << t; // down the corridor
        EXPECT_EQ(glm::mat3(frame.joints[J_HEAD]), glm::mat3(0)) << "at " << t;
    }
    EXPECT_GT(views, 40); // three spans of the robot's view, 16 s in all
}

TEST(AnimationCamera, OrbitRisesFromFeetToHeadAroundTheRobot)
{
    // The camera circles the robot over the first 16 s (most of a turn, and on round to the front
    // by 19.5 s), looking at it, the centre of its view rising from the feet to the head.
    float turned = 0, previous = 0, first_height = 0, last_height = 0;
    for (int i = 0; i <= 195; ++i) {
        float t = 0.1f * i;
        StoryFrame frame;
        story_evaluate(t, frame);
        float angle = atan2f(frame.eye.x, frame.eye.z);
        if (i) {
            float d = angle - previous;
            if (d > 3.14159f) d -= 6.28319f;
            if (d < -3.14159f) d += 6.28319f;
            turned += d;
        }
        previous = angle;
        glm::vec3 forward = -glm::vec3(glm::inverse(frame.view)[2]);
        // The ray passes near the robot's axis.
        float s = -(frame.eye.x * forward.x + frame.eye.z * forward.z) /
                  (forward.x * forward.x + forward.z * forward.z);
        glm::vec3 closest = frame.eye + s * forward;
        EXPECT_LT(glm::length(glm::vec2(closest.x, closest.z)), 0.2f) << "at " << t;
        if (i == 0) first_height = closest.y;
        last_height = closest.y;
        EXPECT_LT(glm::length(glm::vec2(frame.eye.x, frame.eye.z)), 3.f); // inside the room
    }
    EXPECT_GT(turned, 6.2832f);
    EXPECT_LT(first_height, 0.4f);
    EXPECT_GT(last_height, 1.8f);
}

// ---- the walk --------------------------------------------------------------------------------
TEST(AnimationWalk, PlantedFeetDoNotSlide)
{
    const Walk& walk = story_walk();
    for (int side = 0; side < 2; ++side) {
        int ankle = side ? J_ANKLE_R : J_ANKLE_L;
        glm::vec3 anchor;
        bool in_stance = false;
        int stances = 0;
        float worst = 0;
        for (float t = walk_begin(walk) - 1; t <= walk_end(walk) + 1; t += 1.f / 240) {
            bool planted;
            glm::vec3 target = walk_ankle_target(walk, side, t, &planted);
            glm::mat4 world[JOINT_COUNT];
            world_at(t, world);
            glm::vec3 p = glm::vec3(world[ankle][3]);
            if (!planted) {
                in_stance = false;
                continue;
            }
            if (!in_stance) anchor = p, ++stances;
            in_stance = true;
            float slide = glm::length(glm::vec2(p.x - anchor.x, p.z - anchor.z));
            worst = slide > worst ? slide : worst;
            ASSERT_LT(slide, FOOT_SLIDE) << "side " << side << " at " << t;
            ASSERT_NEAR(p.y, 0.10f, FOOT_FLOOR) << "side " << side << " at " << t;
            ASSERT_LT(glm::length(p - target), FOOT_FLOOR) << "side " << side << " at " << t;
            // The foot stays level on the floor and points down the corridor while planted,
            // however the pelvis sways and turns above it.
            glm::vec3 sole = glm::mat3(world[ankle]) * glm::vec3(0, 1, 0);
            glm::vec3 toe = glm::mat3(world[ankle]) * glm::vec3(0, 0, 1);
            ASSERT_GT(sole.y, 0.999f) << "side " << side << " at " << t;
            ASSERT_GT(toe.z, 0.999f) << "side " << side << " at " << t;
        }
        EXPECT_GT(stances, 30);
        printf("side %d: %d stances, worst slide %.2f mm\n", side, stances, worst * 1000);
    }
}

TEST(AnimationWalk, FootfallsAndLampsLandOnTheBeat)
{
    // The music's side of the sync: every footstep's contact (the swinging foot becomes planted)
    // and every corridor lamp's switch-on lies on a beat of content/tempo.h.
    const Walk& walk = story_walk();
    const float beat = seconds_per_beat(), tolerance = 1e-3f;
    EXPECT_NEAR(fmodf(walk.step_time, beat), 0, tolerance); // a whole number of beats per step
    for (int step = 0; step < walk.steps; ++step) {
        float contact = walk_contact_time(walk, step);
        EXPECT_NEAR(contact / beat, floorf(contact / beat + 0.5f), tolerance / beat)
            << "step " << step;
        bool before, after;
        walk_ankle_target(walk, step & 1, contact - 2e-3f, &before);
        walk_ankle_target(walk, step & 1, contact + 2e-3f, &after);
        EXPECT_FALSE(before) << "step " << step << " lands at " << contact;
        EXPECT_TRUE(after) << "step " << step << " lands at " << contact;
    }
    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        if (lights[i].on_time == 0) continue; // on from the start
        EXPECT_NEAR(lights[i].on_time / beat, floorf(lights[i].on_time / beat + 0.5f),
                    tolerance / beat)
            << "light " << i;
    }
    // The first footfall on bar 18, the groove's first kick (tempo.h's map).
    EXPECT_NEAR(walk_contact_time(walk, 0), bar_time(18), tolerance);
}

TEST(AnimationWalk, TorsoTurnsAgainstThePelvisAndTheGazeSteadies)
{
    // Mid-walk: the pelvis turns with the swinging leg, the chest against it, the head keeps
    // most of its gaze down the corridor; the pelvis sways over the stance foot.
    const Walk& walk = story_walk();
    float pelvis_max = 0, chest_min = 0, head_max = 0, sway = 0;
    double correlation = 0;
    for (float t = walk.first_contact + 2; t < walk.first_contact + 18; t += 0.01f) {
        glm::mat4 world[JOINT_COUNT];
        world_at(t, world);
        float pelvis = atan2f(world[J_ROOT][2].x, world[J_ROOT][2].z);
        float chest = atan2f(world[J_CHEST][2].x, world[J_CHEST][2].z);
        float head = atan2f(world[J_HEAD][2].x, world[J_HEAD][2].z);
        pelvis_max = fmaxf(pelvis_max, fabsf(pelvis));
        chest_min = fminf(chest_min, pelvis * chest); // opposite signs: negative
        correlation += pelvis * chest;
        sway = fmaxf(sway, fabsf(world[J_ROOT][3].x));
        if (t > walk.first_contact + 10 && t < walk.first_contact + 18) // no gesture of the head
            head_max = fmaxf(head_max, fabsf(head));
    }
    EXPECT_GT(pelvis_max, 0.5f * walk.twist * 3.14159f / 180);
    EXPECT_LT(correlation, 0);
    EXPECT_LT(head_max, 0.5f * pelvis_max);
    EXPECT_GT(sway, 0.5f * walk.sway);
    printf("pelvis yaw %.1f deg, head yaw %.1f deg, sway %.1f cm\n", pelvis_max * 57.3f,
           head_max * 57.3f, sway * 100);
}

TEST(AnimationWalk, WeightShiftsBeforeTheFirstStep)
{
    // Over the preparation the pelvis moves over the right foot (x < 0) before the left lifts.
    const Walk& walk = story_walk();
    glm::mat4 before[JOINT_COUNT], lift[JOINT_COUNT];
    world_at(walk_begin(walk) - 0.1f, before);
    world_at(walk_lift_time(walk, 0), lift);
    EXPECT_NEAR(before[J_ROOT][3].x, 0, 1e-5f);
    EXPECT_LT(lift[J_ROOT][3].x, -0.5f * walk.sway);
    EXPECT_NEAR(lift[J_ANKLE_L][3].z, 0, 1e-4f); // still standing
}

TEST(AnimationWalk, WalksDownTheCorridorAndArmsSwingAgainstLegs)
{
    const Walk& walk = story_walk();
    glm::mat4 world[JOINT_COUNT];
    world_at(walk_begin(walk) - 0.1f, world);
    EXPECT_NEAR(world[J_ROOT][3].z, 0, 1e-6f);
    world_at(story_duration(), world);
    float end = world[J_ROOT][3].z;
    EXPECT_GT(end, 20.f);
    EXPECT_LT(end, 45.f);                           // the corridor runs at least 45 m along +z
    EXPECT_NEAR(world[J_ANKLE_L][3].z, end, 1e-3f); // standing, feet together
    EXPECT_NEAR(world[J_ANKLE_R][3].z, end, 1e-3f);
    // Arms swing opposite to the legs: the same side's wrist and ankle move against each other
    // relative to the pelvis (negative correlation), and the knee helper takes half the bend.
    double sum = 0, sum_leg = 0, sum_arm = 0, mean_leg = 0, mean_arm = 0;
    int samples = 0;
    for (float t = walk.first_contact + 2; t < walk.first_contact + 20; t += 0.05f) {
        world_at(t, world);
        for (int side = 0; side < 2; ++side) {
            float root = world[J_ROOT][3].z;
            float leg = world[side ? J_ANKLE_R : J_ANKLE_L][3].z - root;
            float arm = world[side ? J_WRIST_R : J_WRIST_L][3].z - root;
            sum += leg * arm, sum_leg += leg * leg, sum_arm += arm * arm;
            mean_leg += leg, mean_arm += arm, ++samples;
        }
        JointPose pose[JOINT_COUNT];
        story_pose(t, pose);
        for (int k = 0; k < 2; ++k) {
            float helper = glm::angle(pose[J_KNEE_HELPER_L + RIG_SIDE_STRIDE * k].rotation);
            float knee = glm::angle(pose[J_KNEE_L + RIG_SIDE_STRIDE * k].rotation);
            ASSERT_NEAR(helper, knee, 0.02f) << "at " << t;
        }
    }
    mean_leg /= samples, mean_arm /= samples;
    double covariance = sum / samples - mean_leg * mean_arm;
    double correlation = covariance / sqrt((sum_leg / samples - mean_leg * mean_leg) *
                                           (sum_arm / samples - mean_arm * mean_arm));
    EXPECT_LT(correlation, -0.8);
}

// ---- the timeline ------------------------------------------------------------------------------
TEST(AnimationTimeline, OneAnimationOfManyKeyframes)
{
    const Animation& a = story_animation();
    EXPECT_GT(story_keyframe_count(), 40);
    EXPECT_EQ(story_keyframe_count(), a.keyframe_count);
    EXPECT_FLOAT_EQ(a.duration, story_duration());
    EXPECT_FLOAT_EQ(intro::duration(), story_duration()); // the intro runs as long as the story
    EXPECT_FLOAT_EQ(story_duration(), bar_time(40));      // tempo.h's 40 bars
    EXPECT_FLOAT_EQ(a.keyframes[a.keyframe_count - 1].time, story_duration());
    EXPECT_FLOAT_EQ(a.keyframes[0].time, 0.f);
    const float* cuts;
    int cut_count = story_cuts(&cuts);
    int pairs = 0;
    for (int k = 1; k < a.keyframe_count; ++k) {
        EXPECT_GE(a.keyframes[k].time, a.keyframes[k - 1].time);
        if (a.keyframes[k].time == a.keyframes[k - 1].time) ++pairs; // a cut: before, after
    }
    EXPECT_EQ(pairs, cut_count);
    EXPECT_GT(animation_data_bytes(), 0);
    EXPECT_LT(animation_data_bytes(), 1024);
    printf("keyframes %d, duration %.1f s, %d cuts, animation data %d bytes\n",
           story_keyframe_count(), story_duration(), cut_count, animation_data_bytes());
}

TEST(AnimationTimeline, LightsSwitchOnInOrder)
{
    const Light* lights = light_table();
    const int count = LIGHT_COUNT;
    ASSERT_LE(count, LIGHT_MAX);
    for (int i = ROOM_LIGHT_COUNT + 1; i < count; ++i) // corridor lights near to far
        ASSERT_GT(lights[i].position.z, lights[i - 1].position.z);
    float switched[LIGHT_MAX];
    for (int i = 0; i < LIGHT_MAX; ++i) switched[i] = -1;
    for (float t = 0; t <= story_duration(); t += 0.01f) {
        StoryFrame frame;
        story_evaluate(t, frame);
        for (int i = 0; i < LIGHT_MAX; ++i) {
            if (i < ROOM_LIGHT_COUNT)
                ASSERT_GT(frame.light_intensity[i], 0.f); // dim from the start
            if (i >= count) {
                ASSERT_EQ(frame.light_intensity[i], 0.f);
                continue;
            }
            if (switched[i] < 0 && frame.light_intensity[i] >= 0.5f * lights[i].intensity)
                switched[i] = t;
            // (a fluorescent start: the tube may drop out within LIGHT_FLICKER of striking)
            if (switched[i] >= 0 && i >= ROOM_LIGHT_COUNT && t > switched[i] + LIGHT_FLICKER)
                ASSERT_GE(frame.light_intensity[i], 0.5f * lights[i].intensity)
                    << "light " << i << " went off";
        }
    }
    for (int i = ROOM_LIGHT_COUNT; i < count; ++i) {
        ASSERT_GE(switched[i], 0) << "light " << i << " never switched on";
        if (i > ROOM_LIGHT_COUNT) EXPECT_GT(switched[i], switched[i - 1] + 0.3f) << "light " << i;
    }
    // They switch on after the robot has looked at the dark doorway, all before the walk.
    const StoryBeat* beats;
    int n = story_beats(&beats);
    float dark = -1;
    for (int b = 0; b < n; ++b)
        if (!strcmp(beats[b].name, "robot_view_dark")) dark = beats[b].time;
    EXPECT_LT(dark, switched[ROOM_LIGHT_COUNT]);
    EXPECT_LT(switched[count - 1], walk_begin(story_walk()));
}

TEST(AnimationTimeline, EndsOnTheEndPose)
{
    StoryFrame end, past, start, before;
    story_evaluate(story_duration(), end);
    story_evaluate(story_duration() + 10, past);
    story_evaluate(0, start);
    story_evaluate(-3, before);
    EXPECT_EQ(memcmp(&end, &past, sizeof end), 0);
    EXPECT_EQ(memcmp(&start, &before, sizeof end), 0);
    EXPECT_GT(walk_end(story_walk()), 60.f);
    EXPECT_LT(walk_end(story_walk()), story_duration()); // the robot stands still at the end
    EXPECT_FLOAT_EQ(end.direction.fade, 1.f);            // black
    EXPECT_FLOAT_EQ(start.direction.fade, 1.f);          // from black
}

TEST(AnimationTimeline, BeatsInOrderInsideTheIntro)
{
    const StoryBeat* beats;
    int n = story_beats(&beats);
    ASSERT_GE(n, 10);
    for (int b = 0; b < n; ++b) {
        EXPECT_GE(beats[b].time, 0.f);
        EXPECT_LE(beats[b].time, story_duration());
        if (b) EXPECT_GT(beats[b].time, beats[b - 1].time);
        // On the grid: every beat falls on an eighth note.
        float eighths = beats[b].time / (0.5f * seconds_per_beat());
        EXPECT_NEAR(eighths, floorf(eighths + 0.5f), 1e-4f) << beats[b].name;
    }
}
