// Content: the L-system (thesis 2.2, 3.6), the skinned robot and the room.
#include "animation/rig.h"
#include "content/content.h"
#include "content/lights.h"
#include "content/room_dimensions.h"
#include <algorithm>
#include <gtest/gtest.h>
#include <math.h>
#include <string.h>
#include <string>
#include <vector>

namespace {

struct MeshHolder {
    Mesh m;
    MeshHolder() { memset(&m, 0, sizeof m); }
    ~MeshHolder() { mesh_free(m); }
};

std::string expand_robot(int steps)
{
    char out[512];
    int n = lsystem_expand(ROBOT_AXIOM, ROBOT_RULES, ROBOT_RULE_COUNT, steps, out, sizeof out);
    EXPECT_GE(n, 0);
    EXPECT_EQ(n, (int)strlen(out));
    return out;
}

// Triangles wound counter-clockwise seen from the side the vertex normals point to.
void check_winding(const Mesh& m)
{
    int bad = 0;
    for (int i = 0; i < m.index_count; i += 3) {
        const Vertex* v[3];
        for (int k = 0; k < 3; ++k) v[k] = &m.vertices[m.indices[i + k]];
        glm::vec3 n = glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
        if (glm::length(n) < 1e-9f) continue;
        bad += glm::dot(n, v[0]->normal + v[1]->normal + v[2]->normal) <= 0;
    }
    EXPECT_EQ(bad, 0);
}

} // namespace

TEST(ContentLSystem, ThesisExample)
{
    // Thesis fig. 2.17: axiom F+F+F+F, F -> FF+F-F+F+FF.
    const LRule rules[] = {{'F', "FF+F-F+F+FF"}};
    char out[1024];
    EXPECT_EQ(lsystem_expand("F+F+F+F", rules, 1, 0, out, sizeof out), 7);
    EXPECT_STREQ(out, "F+F+F+F");
    EXPECT_EQ(lsystem_expand("F+F+F+F", rules, 1, 1, out, sizeof out), 47);
    EXPECT_STREQ(out, "FF+F-F+F+FF+FF+F-F+F+FF+FF+F-F+F+FF+FF+F-F+F+FF");
    // Step 2: 4 * 7 * 7 F's, 3 + 4 * 4 + 28 * 4 signs.
    EXPECT_EQ(lsystem_expand("F+F+F+F", rules, 1, 2, out, sizeof out), 196 + 131);
    // Too small a buffer is reported, not overrun.
    EXPECT_EQ(lsystem_expand("F+F+F+F", rules, 1, 2, out, 100), -1);
    EXPECT_EQ(lsystem_expand("F+F+F+F", rules, 1, 0, out, 7), -1);
}

TEST(ContentLSystem, RobotExpansionByStep)
{
    EXPECT_EQ(expand_robot(0), "R");
    EXPECT_EQ(expand_robot(1), "pT[L][|L]");
    EXPECT_EQ(expand_robot(2), "psc[A][|A]xK[itkzbF][|itkzbF]");
    EXPECT_EQ(expand_robot(3), "psc[ouefM][|ouefM]xnhvj[itkzbdy][|itkzbdy]");
    EXPECT_EQ(expand_robot(4), "psc[ouefwqG][|ouefwqG]xnhvj[itkzbdy][|itkzbdy]");
    EXPECT_EQ(expand_robot(5), "psc[ouefwqggg][|ouefwqggg]xnhvj[itkzbdy][|itkzbdy]");
    EXPECT_EQ(expand_robot(6), expand_robot(5)); // only terminals left
    EXPECT_EQ(ROBOT_LSYSTEM_STEPS, 5);
}

TEST(ContentLSystem, BodyListCounts)
{
    const int expected[6] = {0, 1, 14, 30, 34, 40};
    for (int steps = 0; steps <= 5; ++steps) {
        Body bodies[64];
        EXPECT_EQ(lsystem_bodies(expand_robot(steps).c_str(), bodies, 64), expected[steps])
            << steps;
    }
    Body b[64];
    int n = lsystem_bodies(expand_robot(5).c_str(), b, 64);
    int sweeps = 0, right = 0, fingers = 0, finger_index_sum = 0;
    int per_joint[JOINT_COUNT] = {};
    for (int i = 0; i < n; ++i) {
        sweeps += b[i].kind == BODY_SWEEP;
        right += b[i].right;
        ASSERT_LT(b[i].joint, JOINT_COUNT);
        ++per_joint[b[i].joint];
        if (b[i].joint == J_WRIST_L || b[i].joint == J_WRIST_R) {
            if (b[i].index) ++fingers;
            finger_index_sum += b[i].index;
        }
    }
    EXPECT_EQ(sweeps,
              15); // waist, chest, neck; per side: upper arm, elbow, forearm, thigh, knee, shin
    EXPECT_EQ(n - sweeps, 25);
    EXPECT_EQ(right, 16);  // 9 arm + 7 leg bodies on the right side
    EXPECT_EQ(fingers, 4); // fingers 1 and 2 of each hand (finger 0 has index 0)
    EXPECT_EQ(finger_index_sum, 2 * (1 + 2));
    // Every joint of the rig except the camera's has at least one body.
    for (int j = 0; j < J_CAMERA_PIVOT; ++j) {
        EXPECT_GE(per_joint[j], 1) << j;
    }
    EXPECT_EQ(per_joint[J_CAMERA_PIVOT] + per_joint[J_CAMERA], 0);
    // The mirrored arm uses the right-side joints.
    EXPECT_EQ(per_joint[J_SHOULDER_L], per_joint[J_SHOULDER_R]);
    EXPECT_EQ(per_joint[J_ANKLE_L], per_joint[J_ANKLE_R]);
    // Capacity is respected.
    EXPECT_EQ(lsystem_bodies(expand_robot(5).c_str(), b, 10), 10);
}

TEST(ContentRobot, SkinWeightsAndJoints)
{
    MeshHolder h;
    content_build_robot(h.m);
    ASSERT_GT(h.m.vertex_count, 1000);
    ASSERT_EQ(h.m.index_count % 3, 0);
    for (int i = 0; i < h.m.index_count; ++i) ASSERT_LT(h.m.indices[i], (unsigned)h.m.vertex_count);
    int blended = 0;
    for (int i = 0; i < h.m.vertex_count; ++i) {
        const Vertex& v = h.m.vertices[i];
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.0f, 1e-5f) << i;
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(v.weights[k], 0.0f);
            EXPECT_LT(v.joints[k], JOINT_COUNT);
            EXPECT_LT(v.joints[k], J_CAMERA_PIVOT); // never the camera's joints
        }
        EXPECT_NEAR(glm::length(v.normal), 1, 1e-4f);
        EXPECT_LT(fabsf(glm::dot(v.normal, v.tangent)), 1e-3f);
        EXPECT_GE(v.material, MAT_ROBOT_PAINT);
        EXPECT_LE(v.material, MAT_ROBOT_EYE);
        blended += v.weights.y > 0;
    }
    EXPECT_GT(blended, 100);
    check_winding(h.m);
}

TEST(ContentRobot, AboutTwoMetresTallStandingOnTheFloor)
{
    MeshHolder h;
    content_build_robot(h.m);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (int i = 0; i < h.m.vertex_count; ++i) {
        lo = glm::min(lo, h.m.vertices[i].position);
        hi = glm::max(hi, h.m.vertices[i].position);
    }
    EXPECT_NEAR(lo.y, 0, 0.005f);
    EXPECT_GT(hi.y, 1.9f);
    EXPECT_LT(hi.y, 2.1f);
    EXPECT_LT(hi.x - lo.x, 0.9f); // shoulder width
    EXPECT_NEAR(lo.x, -hi.x, 1e-5f);
    // The visor faces +z and the eye point sits just in front of it.
    glm::vec3 eye = rig_eye();
    float visor_front = -1;
    for (int i = 0; i < h.m.vertex_count; ++i)
        if (h.m.vertices[i].material == MAT_ROBOT_EYE) {
            visor_front = glm::max(visor_front, h.m.vertices[i].position.z);
            EXPECT_GT(h.m.vertices[i].position.z, 0.09f);
            EXPECT_EQ(h.m.vertices[i].joints[0], J_HEAD);
        }
    EXPECT_GT(eye.z, visor_front);
    EXPECT_LT(eye.z, visor_front + 0.05f);
    EXPECT_GT(eye.y, 1.8f);
}

TEST(ContentRobot, BodiesHaveDepth)
{
    // No cardboard from the side: each body's thinnest extent (bind pose, axis-aligned) is at
    // least a quarter of its widest.
    MeshHolder h;
    int starts[65];
    content_build_robot(h.m, starts);
    Body bodies[64];
    int n = lsystem_bodies(expand_robot(ROBOT_LSYSTEM_STEPS).c_str(), bodies, 64);
    ASSERT_EQ(starts[n], h.m.vertex_count);
    float thinnest = 1;
    for (int b = 0; b < n; ++b) {
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (int i = starts[b]; i < starts[b + 1]; ++i) {
            lo = glm::min(lo, h.m.vertices[i].position);
            hi = glm::max(hi, h.m.vertices[i].position);
        }
        glm::vec3 size = hi - lo;
        float ratio = fminf(size.x, fminf(size.y, size.z)) / fmaxf(size.x, fmaxf(size.y, size.z));
        thinnest = fminf(thinnest, ratio);
        EXPECT_GE(ratio, 0.25f) << "body " << b << " (part " << (int)bodies[b].part
                                << "): " << size.x << " x " << size.y << " x " << size.z << " m";
    }
    printf("thinnest body: %.0f %% of its widest\n", thinnest * 100);
}

TEST(ContentRobot, ChamfersFaceOutward)
{
    // The chamfer faces (texture u in the stripe) have unit normals pointing away from their
    // body's middle, turned off the neighbouring main faces: they are the edges that catch
    // the light (their material is the worn metal, see ContentTexture).
    MeshHolder h;
    int starts[65];
    content_build_robot(h.m, starts);
    Body bodies[64];
    int n = lsystem_bodies(expand_robot(ROBOT_LSYSTEM_STEPS).c_str(), bodies, 64);
    int chamfers = 0;
    for (int b = 0; b < n; ++b) {
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (int i = starts[b]; i < starts[b + 1]; ++i) {
            lo = glm::min(lo, h.m.vertices[i].position);
            hi = glm::max(hi, h.m.vertices[i].position);
        }
        glm::vec3 middle = 0.5f * (lo + hi);
        for (int i = starts[b]; i < starts[b + 1]; ++i) {
            const Vertex& v = h.m.vertices[i];
            if (v.uv.x < ROBOT_STRIPE_U + 1e-4f) continue;
            ++chamfers;
            glm::vec3 out = v.position - middle;
            if (bodies[b].kind == BODY_SWEEP) out.y = 0; // from the sweep's axis
            EXPECT_GT(glm::dot(v.normal, out), 0.f) << "body " << b << " vertex " << i;
        }
    }
    EXPECT_GT(chamfers, 500);
}

TEST(ContentRobot, SymmetricLeftRight)
{
    MeshHolder h;
    content_build_robot(h.m);
    auto key = [](glm::vec3 p, int j) {
        return std::to_string(lroundf(p.x * 1e4f)) + "," + std::to_string(lroundf(p.y * 1e4f)) +
               "," + std::to_string(lroundf(p.z * 1e4f)) + "/" + std::to_string(j);
    };
    auto mirror = [](int j) {
        if (j >= J_SHOULDER_L && j <= J_WRIST_L) return j + 4;
        if (j >= J_SHOULDER_R && j <= J_WRIST_R) return j - 4;
        if (j >= J_HIP_L && j <= J_ANKLE_L) return j + 4;
        if (j >= J_HIP_R && j <= J_ANKLE_R) return j - 4;
        return j;
    };
    std::vector<std::string> a, b;
    for (int i = 0; i < h.m.vertex_count; ++i) {
        const Vertex& v = h.m.vertices[i];
        int j = v.weights.x >= v.weights.y && v.weights.x >= v.weights.z ? v.joints[0]
                : v.weights.y >= v.weights.z                             ? v.joints[1]
                                                                         : v.joints[2];
        a.push_back(key(v.position, j));
        b.push_back(key(glm::vec3(-v.position.x, v.position.y, v.position.z), mirror(j)));
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_TRUE(a == b);
}

TEST(ContentRobot, BodiesFollowTheirJoints)
{
    Joint joints[JOINT_COUNT];
    rig_bind_pose(joints);
    auto world = [&](int j) {
        glm::vec3 p(0);
        for (int k = j; k >= 0; k = rig_parent(joints, k)) p += joints[k].position;
        return p;
    };
    MeshHolder h;
    content_build_robot(h.m);
    glm::vec3 elbow = world(J_ELBOW_HELPER_L), knee = world(J_KNEE_HELPER_R);
    int elbow_blend = 0, knee_blend = 0;
    for (int i = 0; i < h.m.vertex_count; ++i) {
        const Vertex& v = h.m.vertices[i];
        // Rigid bodies: all weight on one joint, and that joint is near the body.
        if (v.weights.x == 1.0f) {
            glm::vec3 d = v.position - world(v.joints[0]);
            EXPECT_LT(glm::length(d), 0.45f) << i << " joint " << (int)v.joints[0];
        }
        // The bend regions blend upper, helper and lower joints, helper strongest at the bend.
        if (glm::length(v.position - elbow) < 0.08f && v.position.x > 0.1f) {
            // (a slot with zero weight repeats joint 0)
            if (v.weights.x > 0) {
                EXPECT_EQ(v.joints[0], J_SHOULDER_L);
            }
            if (v.weights.y > 0) {
                EXPECT_EQ(v.joints[1], J_ELBOW_HELPER_L);
            }
            if (v.weights.z > 0) {
                EXPECT_EQ(v.joints[2], J_ELBOW_L);
            }
            elbow_blend += v.weights.y > 0.3f;
            if (v.position.y > elbow.y + 0.01f) {
                EXPECT_GT(v.weights.x, v.weights.z);
            }
            if (v.position.y < elbow.y - 0.01f) {
                EXPECT_LT(v.weights.x, v.weights.z);
            }
        }
        if (glm::length(v.position - knee) < 0.08f && v.position.x < -0.05f) {
            if (v.weights.y > 0) {
                EXPECT_EQ(v.joints[1], J_KNEE_HELPER_R);
            }
            knee_blend += v.weights.y > 0.3f;
        }
        // Far from the bends the limbs are rigid on one joint.
        if (v.position.y > 1.5f && v.position.y < 1.6f && v.position.x > 0.2f) {
            EXPECT_EQ(v.weights.x, 1.0f);
        }
        if (v.position.y < 0.4f && v.position.y > 0.2f) {
            EXPECT_EQ(v.weights.x, 0.0f); // shin: all on the knee (lower) joint
            EXPECT_EQ(v.weights.z, 1.0f);
        }
    }
    EXPECT_GT(elbow_blend, 20);
    EXPECT_GT(knee_blend, 20);
}

TEST(ContentRoom, StaticShellCorridorAndLights)
{
    MeshHolder h;
    content_build_room(h.m);
    ASSERT_GT(h.m.index_count, 0);
    glm::vec3 lo(1e9f), hi(-1e9f);
    int floor_up = 0, ceiling_down = 0;
    for (int i = 0; i < h.m.vertex_count; ++i) {
        const Vertex& v = h.m.vertices[i];
        EXPECT_EQ(v.weights.x, 1.0f);
        EXPECT_EQ(v.weights.y + v.weights.z, 0.0f);
        EXPECT_EQ(v.joints[0] | v.joints[1] | v.joints[2], 0);
        EXPECT_LT(v.material, MAT_LAMP + LIGHT_COUNT); // light i's fixture: MAT_LAMP + i
        EXPECT_NEAR(glm::length(v.normal), 1, 1e-4f);
        EXPECT_LT(fabsf(glm::dot(v.normal, v.tangent)), 1e-3f);
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
        if (v.material == MAT_TREAD_PLATE) {
            if (v.position.y == 0) {
                floor_up += v.normal.y == 1.0f;
            } else {
                ceiling_down += v.normal.y == -1.0f;
            }
        }
        if (v.material == MAT_BRICK) {
            EXPECT_NEAR(v.normal.y, 0, 1e-6f);
        }
    }
    // The room's floor, and the corridor's in MESH_SLICE lengths (render/gpu_mesh.h); ceilings.
    const int corridor_lengths = int(ceilf((CORRIDOR_END - ROOM_HALF) / MESH_SLICE - 0.01f));
    EXPECT_EQ(floor_up, 4 * (1 + corridor_lengths));
    EXPECT_EQ(ceiling_down, 4 * (1 + corridor_lengths));
    EXPECT_NEAR(lo.y, 0, 1e-6f);
    EXPECT_GE(hi.z - 4.0f, 45.0f); // the corridor beyond the room
    check_winding(h.m);

    const Light* lights = light_table();
    EXPECT_GE(CORRIDOR_LIGHT_COUNT, 8);
    EXPECT_GE(ROOM_LIGHT_COUNT, 1);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        glm::vec3 p = lights[i].position;
        EXPECT_EQ(lights[i].group, i < ROOM_LIGHT_COUNT ? LIGHT_GROUP_ROOM : LIGHT_GROUP_CORRIDOR);
        if (i < ROOM_LIGHT_COUNT) { // the room first
            EXPECT_LT(fabsf(p.x), 4.0f);
            EXPECT_LT(fabsf(p.z), 4.0f);
            EXPECT_LT(p.y, 4.0f);
        } else { // then the corridor, near to far, inside it
            EXPECT_LT(fabsf(p.x), 1.25f);
            EXPECT_GT(p.z, 4.0f);
            EXPECT_LT(p.z, hi.z);
            EXPECT_LT(p.y, 3.0f);
            if (i > ROOM_LIGHT_COUNT) {
                EXPECT_GT(p.z, lights[i - 1].position.z);
            }
        }
        EXPECT_GT(p.y, 2.0f);
    }
}

TEST(ContentInfo, Counts)
{
    ContentInfo info = content_info();
    EXPECT_EQ(info.textures, MATERIAL_COUNT);
    EXPECT_EQ(info.meshes, 2);
    EXPECT_EQ(info.bodies, 40);
    EXPECT_EQ(info.lsystem_symbols, (int)expand_robot(ROBOT_LSYSTEM_STEPS).size());
    EXPECT_EQ(info.joints, J_CAMERA_PIVOT); // every joint but the camera's skins something
    EXPECT_GT(info.triangles, 2000);
    EXPECT_GT(info.generator_bytes, 0);
    EXPECT_LT(info.generator_bytes, 4096);
}
