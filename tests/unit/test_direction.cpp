// The direction (issue 14): the camera never enters a mesh, its moves are eased and bounded,
// every named beat is where the rig says it is, and the cards' text is what the font can draw.
#include "animation/story.h"
#include "animation/walk.h"
#include "content/content.h"
#include "content/font.h"
#include "content/room_dimensions.h"
#include <gtest/gtest.h>
#include <math.h>
#include <string.h>
#include <string>
#include <vector>

namespace {

// The bounds, stated here and in the report.
const float SAMPLE_HZ = 240;
const float NEAR_PLANE = 0.05f;     // scene_common.cpp's frame.near_plane
const float MARGIN = 0.05f;         // the near plane's corners lie 0.075 m out at this fov
const float MAX_SPEED = 40;         // degrees per second, except at cuts
const float MAX_ACCELERATION = 120; // degrees per second squared, except at cuts
const float PI = 3.14159265f;

float distance_to_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    // Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
    glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return glm::length(ap);
    glm::vec3 bp = p - b;
    float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return glm::length(bp);
    float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    glm::vec3 cp = p - c;
    float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return glm::length(cp);
    float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    float va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    float denom = 1 / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

bool near_cut(float t, float within)
{
    const float* cuts;
    int n = story_cuts(&cuts);
    for (int i = 0; i < n; ++i)
        if (fabsf(cuts[i] - t) <= within) return true;
    return false;
}

glm::mat3 camera_rotation(float t)
{
    StoryFrame f;
    story_evaluate(t, f);
    return glm::transpose(glm::mat3(f.view));
}

// The rotation from a to b as an angle-axis vector (radians), in world axes.
glm::vec3 rotation_between(const glm::mat3& a, const glm::mat3& b)
{
    glm::quat q = glm::quat_cast(b * glm::transpose(a));
    if (q.w < 0) q = -q;
    float s = sqrtf(q.x * q.x + q.y * q.y + q.z * q.z);
    if (s < 1e-9f) return glm::vec3(0);
    return glm::vec3(q.x, q.y, q.z) / s * (2 * atan2f(s, q.w));
}

struct Frame {
    StoryFrame story;
    glm::mat4 world[JOINT_COUNT];
};

void frame_at(float t, Frame& f)
{
    story_evaluate(t, f.story);
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    story_pose(t, pose);
    rig_world_matrices(rig, pose, f.world);
}

glm::vec3 forward_of(const StoryFrame& f) { return -glm::vec3(glm::inverse(f.view)[2]); }

float beat_named(const char* name)
{
    const StoryBeat* beats;
    int n = story_beats(&beats);
    for (int b = 0; b < n; ++b)
        if (!strcmp(beats[b].name, name)) return beats[b].time;
    return -1;
}

// Distance from point p to the ray from `origin` along unit `direction`.
float ray_distance(glm::vec3 origin, glm::vec3 direction, glm::vec3 p)
{
    glm::vec3 d = p - origin;
    return glm::length(d - direction * glm::dot(d, direction));
}

} // namespace

TEST(DirectionCamera, ClearsEveryMeshAt240Hz)
{
    // Every 1/240 s of the timeline: the distance from the camera to every triangle that is
    // drawn (the room and its props, the robot skinned in its pose of that instant) is at least
    // the near plane plus a margin. In the robot's own view its head is not drawn (its bodies
    // collapse to a point: zero-area triangles, skipped); its neck and chest are checked.
    Mesh room, robot;
    memset(&room, 0, sizeof room);
    memset(&robot, 0, sizeof robot);
    content_build_room(room);
    content_build_robot(robot);
    // Static triangles: bounding spheres once.
    int room_triangles = room.index_count / 3;
    std::vector<glm::vec4> spheres(room_triangles);
    for (int i = 0; i < room_triangles; ++i) {
        glm::vec3 a = room.vertices[room.indices[3 * i]].position;
        glm::vec3 b = room.vertices[room.indices[3 * i + 1]].position;
        glm::vec3 c = room.vertices[room.indices[3 * i + 2]].position;
        glm::vec3 m = (a + b + c) / 3.f;
        float r = fmaxf(glm::length(a - m), fmaxf(glm::length(b - m), glm::length(c - m)));
        spheres[i] = glm::vec4(m, r);
    }
    std::vector<glm::vec3> skinned(robot.vertex_count);
    const float limit = NEAR_PLANE + MARGIN;
    float worst = 1e9f, worst_time = 0, worst_eyes = 1e9f;
    std::string worst_what;
    int samples = int(story_duration() * SAMPLE_HZ) + 1;
    for (int s = 0; s < samples; ++s) {
        float t = s / SAMPLE_HZ;
        StoryFrame f;
        story_evaluate(t, f);
        glm::vec3 eye = f.eye;
        float best = 1e9f;
        const char* what = "";
        for (int i = 0; i < room_triangles; ++i) {
            if (glm::length(eye - glm::vec3(spheres[i])) - spheres[i].w > best) continue;
            const unsigned* x = room.indices + 3 * i;
            float d =
                distance_to_triangle(eye, room.vertices[x[0]].position,
                                     room.vertices[x[1]].position, room.vertices[x[2]].position);
            if (d < best) best = d, what = "the room";
        }
        // The robot: skinned only when the camera is near it (its parts stay within 1.3 m of
        // the pelvis).
        glm::vec3 pelvis = glm::vec3(f.joints[J_ROOT] * glm::vec4(0, 1, 0, 1));
        if (glm::length(eye - pelvis) - 1.3f < best) {
            for (int v = 0; v < robot.vertex_count; ++v) {
                const Vertex& x = robot.vertices[v];
                skinned[v] = skin_point(f.joints, x.joints, x.weights, x.position);
            }
            for (int i = 0; i + 2 < robot.index_count; i += 3) {
                glm::vec3 a = skinned[robot.indices[i]], b = skinned[robot.indices[i + 1]],
                          c = skinned[robot.indices[i + 2]];
                float reach = fmaxf(glm::length(b - a), glm::length(c - a));
                if (glm::length(eye - a) - reach > best) continue;
                if (glm::length(glm::cross(b - a, c - a)) < 1e-10f)
                    continue; // collapsed: not drawn
                float d = distance_to_triangle(eye, a, b, c);
                if (d < best) best = d, what = "the robot";
            }
        }
        if (f.direction.view == STORY_VIEW_EYES) worst_eyes = fminf(worst_eyes, best);
        if (best < worst) worst = best, worst_time = t, worst_what = what;
        ASSERT_GE(best, limit) << "at " << t << " s the camera is " << best << " m from " << what;
    }
    printf("minimum clearance %.3f m (at %.3f s, %s; limit %.3f m), in the robot's view %.3f m, "
           "%d samples\n",
           worst, worst_time, worst_what.c_str(), limit, worst_eyes, samples);
    mesh_free(room);
    mesh_free(robot);
}

TEST(DirectionCamera, AngularSpeedAndAccelerationBounded)
{
    // The camera's orientation sampled at 240 Hz: its angular speed stays under 40 degrees a
    // second and its angular acceleration under MAX_ACCELERATION, except across the story's cuts
    // (where the picture jumps on purpose).
    const float dt = 1 / SAMPLE_HZ;
    int samples = int(story_duration() * SAMPLE_HZ);
    float top_speed = 0, top_speed_at = 0, top_acceleration = 0, top_acceleration_at = 0;
    glm::vec3 previous_velocity(0);
    bool have_previous = false;
    glm::mat3 a = camera_rotation(0);
    for (int s = 0; s < samples; ++s) {
        float t0 = s * dt, t1 = (s + 1) * dt;
        glm::mat3 b = camera_rotation(t1);
        if (near_cut(0.5f * (t0 + t1), dt)) {
            a = b;
            have_previous = false;
            continue;
        }
        glm::vec3 velocity = rotation_between(a, b) / dt * (180 / PI);
        float speed = glm::length(velocity);
        if (speed > top_speed) top_speed = speed, top_speed_at = t0;
        EXPECT_LE(speed, MAX_SPEED) << "at " << t0 << " s";
        if (have_previous) {
            float acceleration = glm::length(velocity - previous_velocity) / dt;
            if (acceleration > top_acceleration)
                top_acceleration = acceleration, top_acceleration_at = t0;
            EXPECT_LE(acceleration, MAX_ACCELERATION) << "at " << t0 << " s";
        }
        previous_velocity = velocity;
        have_previous = true;
        a = b;
    }
    printf("max angular speed %.1f deg/s (at %.2f s; bound %.0f), max angular acceleration "
           "%.1f deg/s^2 (at %.2f s; bound %.0f)\n",
           top_speed, top_speed_at, MAX_SPEED, top_acceleration, top_acceleration_at,
           MAX_ACCELERATION);
}

TEST(DirectionCamera, CutsAreOnTheBarAndEveryCutJumps)
{
    // A cut is where the story cuts: on a beat, and the camera really jumps there.
    const float* cuts;
    int n = story_cuts(&cuts);
    ASSERT_GE(n, 4);
    for (int i = 0; i < n; ++i) {
        float beats = cuts[i] / seconds_per_beat();
        EXPECT_NEAR(beats, floorf(beats + 0.5f), 1e-4f) << "cut at " << cuts[i];
        StoryFrame before, after;
        story_evaluate(cuts[i] - 1e-3f, before);
        story_evaluate(cuts[i], after);
        EXPECT_GT(glm::length(after.eye - before.eye), 0.2f) << "cut at " << cuts[i];
    }
}

TEST(DirectionBeats, EveryBeatIsWhereTheRigSaysItIs)
{
    // Each beat `intro-headless info` lists has a check of what the camera, the robot and the
    // direction do at that instant; a beat without one fails (so none goes unchecked).
    const StoryBeat* beats;
    int n = story_beats(&beats);
    const Walk& walk = story_walk();
    const Light* lights = light_table();
    glm::vec3 eye_point = rig_eye();
    for (int b = 0; b < n; ++b) {
        std::string name = beats[b].name;
        float t = beats[b].time;
        Frame f, soon, just_before;
        frame_at(t, f);
        frame_at(t + 0.25f, soon);
        frame_at(t - 0.02f, just_before);
        const StoryFrame& s = f.story;
        const StoryDirection& d = s.direction;
        glm::vec3 forward = forward_of(s);
        glm::vec3 root = glm::vec3(f.world[J_ROOT][3]), head = glm::vec3(f.world[J_HEAD][3]);
        SCOPED_TRACE(name + " at " + std::to_string(t) + " s");
        if (name == "opening_feet") {
            EXPECT_EQ(d.fade, 0.f);   // faded in
            EXPECT_LT(s.eye.y, 0.6f); // low
            glm::vec3 feet = 0.5f * glm::vec3(f.world[J_ANKLE_L][3] + f.world[J_ANKLE_R][3]);
            EXPECT_LT(ray_distance(s.eye, forward, feet), 0.3f); // looking at the feet
            EXPECT_LT(glm::length(s.eye - feet), 1.3f);          // close
        } else if (name == "title") {
            EXPECT_EQ(d.card, STORY_CARD_TITLE);
            EXPECT_EQ(d.card_alpha, 1.f);
        } else if (name == "orbit_high" || name == "visor_push") {
            EXPECT_NE(d.view, STORY_VIEW_EYES);
            // The eye point carried by the head (its bind pose has no rotation: subtract the
            // head joint's bind position, the rig table's heights summed).
            glm::vec3 head_bind(0, 0, 0);
            for (int j = J_HEAD; j != NO_JOINT;
                 j = RIG_TABLE[j][0] == (signed char)NO_JOINT ? NO_JOINT : RIG_TABLE[j][0])
                head_bind += rig_bind_offset(j);
            glm::vec3 face = glm::vec3(f.world[J_HEAD] * glm::vec4(eye_point - head_bind, 1));
            if (name == "orbit_high") {
                EXPECT_GT(s.eye.y, 1.5f); // at the head's height
                EXPECT_LT(ray_distance(s.eye, forward, glm::vec3(0, s.eye.y, 0)), 0.25f);
            } else {
                EXPECT_LT(glm::length(s.eye - face), 1.f); // close in front of the visor
                EXPECT_GT(s.eye.z, face.z + 0.3f);
                EXPECT_LT(ray_distance(s.eye, forward, face), 0.1f); // looking at it
            }
        } else if (name == "robot_view_dark" || name == "first_lamp") {
            EXPECT_EQ(d.view, STORY_VIEW_EYES);
            EXPECT_EQ(d.hud, 1.f);
            for (int i = ROOM_LIGHT_COUNT; i < LIGHT_COUNT; ++i)
                if (name == "robot_view_dark" || i > ROOM_LIGHT_COUNT)
                    EXPECT_EQ(s.light_intensity[i], 0.f) << "light " << i;
            if (name == "first_lamp") {
                EXPECT_FLOAT_EQ(lights[ROOM_LIGHT_COUNT].on_time, t); // it switches on here
                EXPECT_GT(soon.story.light_intensity[ROOM_LIGHT_COUNT], 0.f);
            }
        } else if (name == "doorway_push") {
            // Pushing in towards the doorway, looking through its opening.
            EXPECT_NE(d.view, STORY_VIEW_EYES);
            EXPECT_GT(ROOM_HALF - s.eye.z, 0.5f);
            EXPECT_LT(ROOM_HALF - s.eye.z, 3.f);
            EXPECT_GT(soon.story.eye.z, s.eye.z + 0.1f);
            EXPECT_GT(forward.z, 0.95f);
            glm::vec3 through = s.eye + forward * ((ROOM_HALF - s.eye.z) / forward.z);
            EXPECT_LT(fabsf(through.x), CORRIDOR_HALF_W - 0.3f);
            EXPECT_GT(through.y, 0.3f);
            EXPECT_LT(through.y, CORRIDOR_H - 0.4f);
        } else if (name == "tilt_start" || name == "tilt_end") {
            // The robot's gaze (its eyes' camera) level and still at the start, pitched down
            // and still at the end.
            glm::vec3 gaze = -glm::vec3(story_camera_matrix(f.world, STORY_VIEW_EYES)[2]);
            glm::vec3 gaze_before =
                -glm::vec3(story_camera_matrix(just_before.world, STORY_VIEW_EYES)[2]);
            float pitch = asinf(gaze.y) * 180 / PI;
            float speed = acosf(fminf(1.f, glm::dot(gaze, gaze_before))) * 180 / PI / 0.02f;
            EXPECT_LT(speed, 3.f); // degrees per second: at rest
            if (name == "tilt_start") {
                EXPECT_EQ(d.view, STORY_VIEW_EYES);
                EXPECT_NEAR(pitch, 0, 2);
                glm::vec3 later = -glm::vec3(story_camera_matrix(soon.world, STORY_VIEW_EYES)[2]);
                EXPECT_LT(later.y, gaze.y - 0.01f); // and then it goes down
            } else {
                EXPECT_EQ(just_before.story.direction.view, STORY_VIEW_EYES);
                EXPECT_LT(pitch, -40.f);
            }
        } else if (name == "weight_shift") {
            // Both feet down, the pelvis over the right foot before the left one lifts.
            bool left, right;
            walk_ankle_target(walk, 0, t, &left);
            walk_ankle_target(walk, 1, t, &right);
            EXPECT_TRUE(left && right);
            EXPECT_LT(root.x, -0.25f * walk.sway);
            EXPECT_LT(t, walk_lift_time(walk, 0));
            EXPECT_GT(t, walk_begin(walk));
        } else if (name == "first_step") {
            EXPECT_FLOAT_EQ(walk_contact_time(walk, 0), t);
            bool before, after;
            walk_ankle_target(walk, 0, t - 0.01f, &before);
            walk_ankle_target(walk, 0, t + 0.01f, &after);
            EXPECT_FALSE(before);
            EXPECT_TRUE(after);
        } else if (name == "doorway_turn") {
            EXPECT_LT(fabsf(root.z - ROOM_HALF), 1.f); // at the doorway
            glm::vec3 face = glm::mat3(f.world[J_HEAD]) * glm::vec3(0, 0, 1);
            EXPECT_GT(atan2f(face.x, face.z) * 180 / PI, 25.f); // looking at the door post
        } else if (name == "walk_from_above") {
            EXPECT_EQ(d.view, STORY_VIEW_ROBOT);
            EXPECT_GT(s.eye.y, head.y + 0.3f);
            EXPECT_LT(s.eye.z, root.z);
            EXPECT_LT(forward.y, -0.3f);
            EXPECT_LT(s.eye.y, CORRIDOR_H - 0.3f);
        } else if (name == "legs_orbit") {
            EXPECT_LT(s.eye.y, 0.8f); // at the knees
            EXPECT_LT(fabsf(s.eye.x), CORRIDOR_HALF_W - 0.15f);
            float away = glm::length(glm::vec2(s.eye.x - root.x, s.eye.z - root.z));
            EXPECT_GT(away, 0.8f);
            EXPECT_LT(away, 1.4f);
            EXPECT_LT(ray_distance(s.eye, forward, glm::vec3(root.x, s.eye.y, root.z)), 0.3f);
        } else if (name == "robot_view_walk") {
            EXPECT_EQ(d.view, STORY_VIEW_EYES);
            EXPECT_GT(soon.story.walked - s.walked, 0.15f); // walking (0.6 m/s or more)
        } else if (name == "walk_end") {
            EXPECT_FLOAT_EQ(walk_contact_time(walk, walk.steps - 1), t); // the last footfall
            EXPECT_NEAR(s.walked, walk_distance(walk), 0.01f);
        } else if (name == "credits") {
            EXPECT_EQ(d.card, STORY_CARD_CREDITS);
            EXPECT_EQ(d.card_alpha, 1.f);
        } else if (name == "end") {
            EXPECT_FLOAT_EQ(t, story_duration());
            EXPECT_EQ(d.fade, 1.f);
        } else {
            ADD_FAILURE() << "beat " << name << " has no check here";
        }
    }
}

TEST(DirectionText, TheFontDrawsEveryCharacterOfTheCards)
{
    // Every character the cards and the readouts show has a glyph (space aside), and every
    // glyph has ink.
    std::string texts = std::string(story_title()) + story_group() + story_thanks() +
                        "optics bar hdg dist lamps m:+-./0123456789";
    const char* const(*credits)[2];
    int count = story_credits(&credits);
    for (int i = 0; i < count; ++i) texts += std::string(credits[i][0]) + credits[i][1];
    for (char c : texts)
        if (c != ' ') EXPECT_NE(font_glyph(c), 0) << "'" << c << "' has no glyph";
    const int size = 32;
    unsigned char distances[size * size];
    for (int g = 1; g < font_glyph_count(); ++g) {
        font_glyph_distances(g, size, distances);
        int ink = 0;
        for (int i = 0; i < size * size; ++i) ink += distances[i] < 255 * 0.25f / FONT_RANGE;
        EXPECT_GT(ink, 4) << "glyph " << g;
    }
    font_glyph_distances(0, size, distances);
    for (int i = 0; i < size * size; ++i) ASSERT_EQ(distances[i], 255);
}

TEST(DirectionStory, TheVisorLightsUpBeforeTheCutIntoTheEyes)
{
    // Dim while the camera circles; full by the time it pushes in to the visor (bar 9.5).
    StoryDirection d;
    story_direction(bar_time(4), d);
    EXPECT_NEAR(d.visor, 0.3f, 1e-4f);
    story_direction(bar_time(9, 2), d);
    EXPECT_NEAR(d.visor, 1.f, 1e-4f);
    float previous = 0;
    for (float t = 0; t < story_duration(); t += 0.1f) {
        story_direction(t, d);
        EXPECT_GE(d.visor, previous - 1e-5f) << "at " << t; // it only brightens
        previous = d.visor;
    }
}

TEST(DirectionStory, FadesInFromBlackAndOutToBlack)
{
    StoryDirection d;
    story_direction(0, d);
    EXPECT_EQ(d.fade, 1.f);
    story_direction(1, d);
    EXPECT_GT(d.fade, 0.f);
    EXPECT_LT(d.fade, 1.f);
    story_direction(story_duration() - 3, d);
    EXPECT_EQ(d.fade, 0.f);
    story_direction(story_duration(), d);
    EXPECT_EQ(d.fade, 1.f);
    // The robot's view boots in over a beat after each cut into it.
    float in = -1;
    for (float t = 0; t < story_duration(); t += 0.05f) {
        story_direction(t, d);
        if (d.view == STORY_VIEW_EYES && in < 0) in = t;
        if (in >= 0 && d.view == STORY_VIEW_EYES && t - in < 0.8f * seconds_per_beat())
            EXPECT_LT(d.hud, 1.f) << "at " << t;
    }
    EXPECT_GT(in, 0.f);
}
