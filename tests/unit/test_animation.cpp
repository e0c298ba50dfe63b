// Skeletal animation, the camera rig and the story timeline (issue 5).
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
const float CONTINUITY_ANGLE = 0.01f;    // radians a joint (world) may turn within 2 epsilon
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

TEST(AnimationDecode, QuantisedStreamOnlyChangedComponents)
{
    const signed char stream[] = {
        0, 1, J_CAMERA_PIVOT, 1 | 4 | 16, 10,  -20, 64, // t 0: pivot x 0.3, z -0.6, yaw 90
        8, 1, J_HEAD,         8,          -32,          // t 2: head pitch -45 (face tilts up)
        2, 0,                                           // t 2.5: everything holds
    };
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    Keyframe keys[3];
    EXPECT_EQ(animation_count_keys(stream, sizeof stream), 3);
    EXPECT_EQ(animation_decode(stream, 3, bind, keys), int(sizeof stream));
    EXPECT_FLOAT_EQ(keys[1].time, 2.f);
    EXPECT_FLOAT_EQ(keys[2].time, 2.5f);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(keys[k].pose[J_CAMERA_PIVOT].position.x, 0.3f, 1e-6f);
        EXPECT_NEAR(keys[k].pose[J_CAMERA_PIVOT].position.y, 0.f, 1e-6f);
        EXPECT_NEAR(keys[k].pose[J_CAMERA_PIVOT].position.z, -0.6f, 1e-6f);
        glm::vec3 forward = keys[k].pose[J_CAMERA_PIVOT].rotation * glm::vec3(0, 0, 1);
        EXPECT_NEAR(forward.x, 1.f, 1e-5f); // yaw 90: +z turns to +x
        EXPECT_EQ(keys[k].pose[J_HIP_L].position, bind[J_HIP_L].position);
    }
    glm::vec3 face = keys[2].pose[J_HEAD].rotation * glm::vec3(0, 0, 1);
    EXPECT_NEAR(face.y, sinf(0.785398f), 1e-5f); // -45 about x turns +z up
    EXPECT_NEAR(keys[0].pose[J_HEAD].rotation.w, 1.f, 1e-6f);
}

TEST(AnimationInterpolation, PoseContinuousAcrossEveryKeyframe)
{
    const Animation& a = story_animation();
    for (int k = 0; k < a.keyframe_count; ++k) {
        float t = a.keyframes[k].time;
        glm::mat4 before[JOINT_COUNT], after[JOINT_COUNT];
        world_at(t - CONTINUITY_EPSILON, before);
        world_at(t + CONTINUITY_EPSILON, after);
        JointPose pose[JOINT_COUNT];
        story_pose(t + CONTINUITY_EPSILON, pose);
        for (int j = 0; j < JOINT_COUNT; ++j) {
            ASSERT_LT(glm::length(glm::vec3(after[j][3] - before[j][3])), CONTINUITY_POSITION)
                << "joint " << j << " at keyframe " << k << " (" << t << " s)";
            ASSERT_LT(angle_between(before[j], after[j]), CONTINUITY_ANGLE)
                << "joint " << j << " at keyframe " << k << " (" << t << " s)";
            ASSERT_NEAR(glm::length(pose[j].rotation), 1.f, 1e-5f);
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
TEST(AnimationCamera, ViewIsExtractedFromTheCameraJoint)
{
    for (float t = 0; t <= story_duration(); t += 0.73f) {
        StoryFrame frame;
        story_evaluate(t, frame);
        glm::mat4 world[JOINT_COUNT];
        world_at(t, world);
        glm::mat4 camera = glm::inverse(frame.view);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                ASSERT_NEAR(camera[c][r], world[J_CAMERA][c][r], 1e-4f) << "at " << t;
        ASSERT_LT(glm::length(frame.eye - glm::vec3(world[J_CAMERA][3])), 1e-5f);
        ASSERT_GT(frame.fov_y, 0.3f);
    }
}

TEST(AnimationCamera, RobotViewSitsInTheRobotsEyes)
{
    glm::vec3 eye = rig_eye();
    const StoryBeat* beats;
    int n = story_beats(&beats);
    int views = 0;
    for (int b = 0; b < n; ++b) {
        if (strncmp(beats[b].name, "robot_view", 10) && strcmp(beats[b].name, "final_view"))
            continue;
        ++views;
        StoryFrame frame;
        story_evaluate(beats[b].time, frame);
        glm::mat4 world[JOINT_COUNT];
        world_at(beats[b].time, world);
        // The eye carried by the head joint (bind: the head's frame is the world's).
        glm::vec3 head_bind(0, 1.82f, 0);
        glm::vec3 robot_eye = glm::vec3(world[J_HEAD] * glm::vec4(eye - head_bind, 1));
        EXPECT_LT(glm::length(frame.eye - robot_eye), 1e-3f) << beats[b].name;
        glm::vec3 forward = -glm::vec3(glm::inverse(frame.view)[2]);
        EXPECT_GT(forward.z, 0.99f) << beats[b].name; // looking down the corridor
    }
    EXPECT_EQ(views, 3);
}

TEST(AnimationCamera, OrbitRisesFromFeetToHeadAroundTheRobot)
{
    // The camera circles the robot over the first 16 s (over a full turn), looking at it,
    // the centre of its view rising from the feet to the head.
    float turned = 0, previous = 0, first_height = 0, last_height = 0;
    for (int i = 0; i <= 160; ++i) {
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
        EXPECT_LT(glm::length(glm::vec2(closest.x, closest.z)), 0.05f) << "at " << t;
        if (i == 0) first_height = closest.y;
        last_height = closest.y;
        EXPECT_LT(glm::length(glm::vec2(frame.eye.x, frame.eye.z)), 3.5f); // inside the room
    }
    EXPECT_GT(turned, 6.2832f);
    EXPECT_LT(first_height, 0.5f);
    EXPECT_GT(last_height, 1.6f);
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
        for (float t = walk_begin(walk); t <= walk_end(walk) + 0.5f; t += 1.f / 240) {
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
            // The foot stays level on the floor while planted.
            glm::vec3 sole = glm::mat3(world[ankle]) * glm::vec3(0, 1, 0);
            ASSERT_GT(sole.y, 0.999f) << "side " << side << " at " << t;
        }
        EXPECT_GT(stances, 30);
        printf("side %d: %d stances, worst slide %.2f mm\n", side, stances, worst * 1000);
    }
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
    for (float t = walk.start + 2; t < walk.start + 20; t += 0.05f) {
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
            float helper = glm::angle(pose[J_KNEE_HELPER_L + 4 * k].rotation);
            float knee = glm::angle(pose[J_KNEE_L + 4 * k].rotation);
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
    EXPECT_FLOAT_EQ(a.keyframes[a.keyframe_count - 1].time, story_duration());
    EXPECT_FLOAT_EQ(a.keyframes[0].time, 0.f);
    for (int k = 1; k < a.keyframe_count; ++k)
        EXPECT_GT(a.keyframes[k].time, a.keyframes[k - 1].time);
    EXPECT_GE(story_duration(), 60.f);
    EXPECT_LE(story_duration(), 90.f);
    EXPECT_GT(animation_data_bytes(), 0);
    EXPECT_LT(animation_data_bytes(), 1024);
    printf("keyframes %d, duration %.1f s, animation data %d bytes\n", story_keyframe_count(),
           story_duration(), animation_data_bytes());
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
            if (switched[i] >= 0 && i >= ROOM_LIGHT_COUNT)
                ASSERT_GE(frame.light_intensity[i], 0.5f * lights[i].intensity)
                    << "light " << i << " went off";
        }
    }
    for (int i = ROOM_LIGHT_COUNT; i < count; ++i) {
        ASSERT_GE(switched[i], 0) << "light " << i << " never switched on";
        if (i > ROOM_LIGHT_COUNT) EXPECT_GT(switched[i], switched[i - 1] + 0.3f) << "light " << i;
    }
    // They switch on in the robot's view, before the walk.
    const StoryBeat* beats;
    int n = story_beats(&beats);
    float dark = -1, lit = -1;
    for (int b = 0; b < n; ++b) {
        if (!strcmp(beats[b].name, "robot_view_dark")) dark = beats[b].time;
        if (!strcmp(beats[b].name, "robot_view_lit")) lit = beats[b].time;
    }
    EXPECT_LT(dark, switched[ROOM_LIGHT_COUNT]);
    EXPECT_GT(lit, switched[count - 1]);
    EXPECT_LT(lit, story_walk().start);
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
}

TEST(AnimationTimeline, BeatsInOrderInsideTheIntro)
{
    const StoryBeat* beats;
    int n = story_beats(&beats);
    ASSERT_GE(n, 7);
    const char* expected[] = {"orbit_low",       "orbit_high", "robot_view_dark", "robot_view_lit",
                              "walk_from_above", "legs_orbit", "final_view"};
    int found = 0;
    for (int b = 0; b < n; ++b) {
        EXPECT_GE(beats[b].time, 0.f);
        EXPECT_LE(beats[b].time, story_duration());
        if (b) EXPECT_GT(beats[b].time, beats[b - 1].time);
        for (const char* e : expected) found += !strcmp(beats[b].name, e);
    }
    EXPECT_EQ(found, 7);
    // The walk from above: the camera above the robot's head, behind it, looking down at it.
    for (int b = 0; b < n; ++b) {
        StoryFrame frame;
        story_evaluate(beats[b].time, frame);
        glm::mat4 world[JOINT_COUNT];
        world_at(beats[b].time, world);
        glm::vec3 head = glm::vec3(world[J_HEAD][3]), root = glm::vec3(world[J_ROOT][3]);
        glm::vec3 forward = -glm::vec3(glm::inverse(frame.view)[2]);
        if (!strcmp(beats[b].name, "walk_from_above")) {
            EXPECT_GT(frame.eye.y, head.y + 0.2f);
            EXPECT_LT(frame.eye.z, root.z);
            EXPECT_LT(forward.y, -0.5f);
            EXPECT_LT(frame.eye.y, 3.f); // under the corridor's ceiling
        }
        if (!strcmp(beats[b].name, "legs_orbit")) {
            EXPECT_LT(frame.eye.y, 0.8f);
            EXPECT_GT(fabsf(frame.eye.x - root.x), 0.7f); // from the side
            EXPECT_LT(fabsf(frame.eye.x), 1.2f);          // inside the corridor (walls at 1.25)
            printf("legs orbit: eye %.2f %.2f %.2f, robot z %.2f\n", frame.eye.x, frame.eye.y,
                   frame.eye.z, root.z);
        }
    }
}
