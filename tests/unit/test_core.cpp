// The core's own helpers: letterboxing, the GL table loader, quads and boxes.
#include <gtest/gtest.h>
#include <string.h>
#include <string>
#include <vector>
#include "content/mesh.h"
#include "core/intro.h"
#include "gl/gl_api.h"

TEST(Letterbox, FitsSixteenByNineCentred)
{
    Viewport wide = letterbox({0, 0, 2560, 1080}); // 21:9: bars left and right
    EXPECT_EQ(wide.height, 1080);
    EXPECT_EQ(wide.width, 1920);
    EXPECT_EQ(wide.x, 320);
    EXPECT_EQ(wide.y, 0);
    Viewport tall = letterbox({0, 0, 1280, 1024}); // 5:4: bars top and bottom
    EXPECT_EQ(tall.width, 1280);
    EXPECT_EQ(tall.height, 720);
    EXPECT_EQ(tall.y, 152);
    Viewport exact = letterbox({10, 20, 1920, 1080});
    EXPECT_EQ(exact.x, 10);
    EXPECT_EQ(exact.y, 20);
    EXPECT_EQ(exact.width, 1920);
    EXPECT_EQ(exact.height, 1080);
}

static std::vector<std::string> asked;
static void* fake_loader(const char* name)
{
    asked.push_back(name);
    static char dummy;
    return strcmp(name, "glClear") == 0 ? nullptr : &dummy; // one name "missing"
}

TEST(GlLoader, AsksForEveryPrefixedNameAndCountsMissing)
{
    asked.clear();
    GlApi saved = gl; // GL tests of the same binary use the real table: restore it afterwards
    const char* missing = nullptr;
    int failures = gl_load(fake_loader, &missing);
    EXPECT_EQ(failures, 1);
    ASSERT_NE(missing, nullptr);
    EXPECT_STREQ(missing, "Clear");
    EXPECT_EQ(asked.size(), sizeof(GlApi) / sizeof(void*)); // one name per table slot
    for (const std::string& name : asked) EXPECT_EQ(name.rfind("gl", 0), 0u) << name;
    EXPECT_EQ(gl.Clear, nullptr);
    EXPECT_NE((void*)gl.Viewport, nullptr);
    gl = saved;
}

TEST(Mesh, QuadFacesAlongCrossProductWithTangentAlongU)
{
    Mesh m = {};
    mesh_add_quad(m, {0, 0, 0}, {2, 0, 0}, {0, 0, -2}, 1, 3); // floor facing up (+y)
    ASSERT_EQ(m.vertex_count, 4);
    ASSERT_EQ(m.index_count, 6);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(m.vertices[i].normal.y, 1, 1e-6);
        EXPECT_NEAR(m.vertices[i].tangent.x, 1, 1e-6);
        EXPECT_EQ(m.vertices[i].material, 3);
        EXPECT_FLOAT_EQ(m.vertices[i].weights.x + m.vertices[i].weights.y + m.vertices[i].weights.z,
                        1);
    }
    // Triangles wind counter-clockwise seen from the normal's side.
    for (int t = 0; t < 2; ++t) {
        glm::vec3 a = m.vertices[m.indices[3 * t]].position,
                  b = m.vertices[m.indices[3 * t + 1]].position,
                  c = m.vertices[m.indices[3 * t + 2]].position;
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), glm::vec3(0, 1, 0)), 0);
    }
    // uv follows the world position: the texture continues across neighbouring quads.
    EXPECT_NEAR(m.vertices[1].uv.x - m.vertices[0].uv.x, 2, 1e-6);
    mesh_free(m);
}

TEST(Mesh, BoxNormalsPointOutOrIn)
{
    for (bool inward : {false, true}) {
        Mesh m = {};
        glm::vec3 lo(-1, 0, -2), hi(3, 1, 2), centre = (lo + hi) * 0.5f;
        mesh_add_box(m, lo, hi, inward, 1, 0);
        ASSERT_EQ(m.vertex_count, 24);
        ASSERT_EQ(m.index_count, 36);
        for (int i = 0; i < m.vertex_count; ++i) {
            const Vertex& v = m.vertices[i];
            float side = glm::dot(v.normal, v.position - centre);
            EXPECT_TRUE(inward ? side < 0 : side > 0) << i;
            EXPECT_NEAR(glm::dot(v.normal, v.tangent), 0, 1e-6);
        }
        for (int t = 0; t < m.index_count / 3; ++t) {
            const Vertex &a = m.vertices[m.indices[3 * t]], &b = m.vertices[m.indices[3 * t + 1]],
                         &c = m.vertices[m.indices[3 * t + 2]];
            EXPECT_GT(
                glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal),
                0);
        }
        mesh_free(m);
    }
}
