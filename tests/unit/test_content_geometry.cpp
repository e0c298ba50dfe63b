// Content: sweep generator (thesis 3.3), tangents (eq. 2.15), height-to-normal (3.2), blocks.
#include "content/content.h"
#include <gtest/gtest.h>
#include <math.h>
#include <string.h>

namespace {

struct MeshHolder {
    Mesh m;
    MeshHolder() { memset(&m, 0, sizeof m); }
    ~MeshHolder() { mesh_free(m); }
};

const float kHeights[4] = {0.0f, 0.3f, 0.5f, 1.0f};
const float kRadii[4] = {0.2f, 0.25f, 0.25f, 0.15f};

SweepDesc sweep_desc(int points, int rings, float chamfer, bool smooth)
{
    SweepDesc d = {points,          rings, kHeights, kRadii,
                   chamfer,         1,     1,        glm::vec3(0.5f, 0.1f, -0.2f),
                   MAT_ROBOT_PAINT, smooth};
    return d;
}

// Every normal unit and pointing away from the sweep's axis; every tangent unit, orthogonal to
// the normal and following +u along its ring.
void check_sweep_frames(const Mesh& m, const SweepDesc& d)
{
    int per_ring = d.smooth ? d.points + 1 : 2 * d.points;
    for (int i = 0; i < m.vertex_count; ++i) {
        const Vertex& v = m.vertices[i];
        glm::vec3 radial = v.position - d.origin;
        radial.y = 0;
        radial = glm::normalize(radial);
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << i;
        EXPECT_GT(glm::dot(v.normal, radial), 0.5f) << i;
        EXPECT_NEAR(glm::length(v.tangent), 1.0f, 1e-4f) << i;
        EXPECT_LT(fabsf(glm::dot(v.tangent, v.normal)), 1e-3f) << i;
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.0f);
        EXPECT_GE(v.uv.y, 0.0f);
        EXPECT_LE(v.uv.y, 1.0f);
        // The neighbour along +u in the same ring (the same face when faceted).
        int k = i % per_ring;
        bool has_next = d.smooth ? k + 1 < per_ring : (k & 1) == 0;
        if (has_next) {
            const Vertex& w = m.vertices[i + 1];
            EXPECT_GT(w.uv.x, v.uv.x);
            glm::vec3 along = glm::normalize(w.position - v.position);
            if (!d.smooth) { // the face's chord
                EXPECT_GT(glm::dot(v.tangent, along), 0.999f) << i;
            }
        }
        if (d.smooth) { // the circle's direction of increasing angle
            float a = atan2f(radial.x, radial.z);
            EXPECT_GT(glm::dot(v.tangent, glm::vec3(cosf(a), 0, -sinf(a))), 0.98f) << i;
        }
    }
}

} // namespace

TEST(ContentSweep, FacetedCounts)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(8, 4, 0.4f, false);
    EXPECT_EQ(sweep_generate(h.m, d), 0);
    EXPECT_EQ(h.m.vertex_count, 4 * 2 * 8); // 2 vertices per point per ring (own face columns)
    EXPECT_EQ(h.m.index_count / 3, 2 * 8 * 3);
}

TEST(ContentSweep, SmoothCounts)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(12, 3, 0, true);
    sweep_generate(h.m, d);
    EXPECT_EQ(h.m.vertex_count, 3 * 13); // points + 1 per ring (the seam)
    EXPECT_EQ(h.m.index_count / 3, 2 * 12 * 2);
}

TEST(ContentSweep, FacetedFrames)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(8, 4, 0.4f, false);
    sweep_generate(h.m, d);
    check_sweep_frames(h.m, d);
}

TEST(ContentSweep, SmoothFrames)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(12, 4, 0, true);
    sweep_generate(h.m, d);
    check_sweep_frames(h.m, d);
    // The seam's two columns share one normal.
    for (int r = 0; r < 4; ++r)
        EXPECT_LT(glm::length(h.m.vertices[r * 13].normal - h.m.vertices[r * 13 + 12].normal),
                  1e-5f);
}

TEST(ContentSweep, SquashedFramesStayOrthogonal)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(8, 4, 0.4f, false);
    d.squash_x = 1.3f, d.squash_z = 0.7f;
    sweep_generate(h.m, d);
    for (int i = 0; i < h.m.vertex_count; ++i)
        EXPECT_LT(fabsf(glm::dot(h.m.vertices[i].tangent, h.m.vertices[i].normal)), 1e-3f);
}

TEST(ContentSweep, ChamferPairsAtStatedOffset)
{
    const int n = 16;
    const float c = 0.35f, step = 6.28318531f / n;
    for (int k = 0; k < n; ++k) {
        float gap = sweep_angle(k + 1, n, c) - sweep_angle(k, n, c);
        // Pairs (odd, next even) are close: (1 - 2c) steps; the wide faces (even, odd) 1 + 2c.
        EXPECT_NEAR(gap, (k & 1 ? 1 - 2 * c : 1 + 2 * c) * step, 1e-5f) << k;
    }
    // Even points shifted by -c steps, odd by +c (half-step phase: face (0, 1) faces +z).
    EXPECT_NEAR(sweep_angle(0, n, c), (-0.5f - c) * step, 1e-6f);
    EXPECT_NEAR(sweep_angle(1, n, c), (0.5f + c) * step, 1e-6f);

    // The generated positions sit at those angles, and the chamfer faces use the stripe.
    MeshHolder h;
    SweepDesc d = sweep_desc(n, 2, c, false);
    d.origin = glm::vec3(0);
    sweep_generate(h.m, d);
    for (int face = 0; face < n; ++face) {
        const Vertex& a = h.m.vertices[2 * face];
        const Vertex& b = h.m.vertices[2 * face + 1];
        float angle_a = atan2f(a.position.x, a.position.z),
              angle_b = atan2f(b.position.x, b.position.z);
        float span = fmodf(angle_b - angle_a + 4 * 3.14159265f, 2 * 3.14159265f);
        EXPECT_NEAR(span, (face & 1 ? 1 - 2 * c : 1 + 2 * c) * step, 1e-4f) << face;
        float chord = glm::length(b.position - a.position);
        EXPECT_NEAR(chord, 2 * kRadii[0] * sinf(span / 2), 1e-5f);
        if (face & 1) {
            EXPECT_NEAR(a.uv.x, ROBOT_STRIPE_U, 1e-6f);
            EXPECT_NEAR(b.uv.x, 1.0f, 1e-6f);
        } else {
            EXPECT_NEAR(a.uv.x, 0.0f, 1e-6f);
            EXPECT_NEAR(b.uv.x, ROBOT_STRIPE_U, 1e-6f);
        }
    }
    // Wide face 0 is centred on +z.
    glm::vec3 mid = h.m.vertices[0].position + h.m.vertices[1].position;
    EXPECT_NEAR(mid.x, 0, 1e-5f);
    EXPECT_GT(mid.z, 0);
}

TEST(ContentTangent, AxisAlignedTriangle)
{
    glm::vec3 t = triangle_tangent(glm::vec3(0), glm::vec3(2, 0, 0), glm::vec3(0, 3, 0),
                                   glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1));
    EXPECT_NEAR(t.x, 2, 1e-6f);
    EXPECT_NEAR(t.y, 0, 1e-6f);
    EXPECT_NEAR(t.z, 0, 1e-6f);
}

TEST(ContentTangent, HandWorkedEquation215)
{
    // E1 = (2,1,0), E2 = (0,3,1); dU1 = 0.5, dV1 = 0, dU2 = 0.25, dV2 = 0.5; det = 0.25;
    // T = (dV2 E1 - dV1 E2) / det = (4, 2, 0). Check: E1 = dU1 T + dV1 B and E2 = dU2 T + dV2 B
    // with B = (dU1 E2 - dU2 E1) / det = (-2, 5, 2).
    glm::vec3 t =
        triangle_tangent(glm::vec3(1, 1, 0), glm::vec3(3, 2, 0), glm::vec3(1, 4, 1),
                         glm::vec2(0.5f, 0.5f), glm::vec2(1.0f, 0.5f), glm::vec2(0.75f, 1.0f));
    EXPECT_NEAR(t.x, 4, 1e-5f);
    EXPECT_NEAR(t.y, 2, 1e-5f);
    EXPECT_NEAR(t.z, 0, 1e-5f);
    // A degenerate mapping yields nothing rather than infinities.
    glm::vec3 z = triangle_tangent(glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0),
                                   glm::vec2(0), glm::vec2(0), glm::vec2(0));
    EXPECT_EQ(glm::length(z), 0);
}

TEST(ContentHeightNormal, FlatMapIsUp)
{
    float h[16 * 16];
    for (int i = 0; i < 256; ++i) h[i] = 0.37f;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            glm::vec3 n = height_to_normal(h, 16, x, y, 5.0f);
            EXPECT_NEAR(n.x, 0, 1e-6f);
            EXPECT_NEAR(n.y, 0, 1e-6f);
            EXPECT_NEAR(n.z, 1, 1e-6f);
        }
    unsigned char packed[16 * 16 * 4];
    height_to_normal_map(h, 16, 5.0f, packed);
    for (int i = 0; i < 256; ++i) {
        EXPECT_EQ(packed[4 * i + 0], 128);
        EXPECT_EQ(packed[4 * i + 1], 128);
        EXPECT_EQ(packed[4 * i + 2], 255);
        EXPECT_EQ(packed[4 * i + 3], 255);
    }
}

TEST(ContentHeightNormal, RampGivesAnalyticSlope)
{
    const float k = 0.05f, strength = 4.0f; // height per texel, texels per unit height
    float hx[16 * 16], hy[16 * 16];
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) hx[y * 16 + x] = k * x, hy[y * 16 + x] = k * y;
    float s = k * strength; // the slope dh/dx in texel units
    for (int y = 1; y < 15; ++y)
        for (int x = 1; x < 15; ++x) {
            glm::vec3 n = height_to_normal(hx, 16, x, y, strength);
            EXPECT_NEAR(n.x, -s / sqrtf(1 + s * s), 1e-5f);
            EXPECT_NEAR(n.y, 0, 1e-6f);
            EXPECT_NEAR(n.z, 1 / sqrtf(1 + s * s), 1e-5f);
            // Height rising with y (up = +v) tilts the normal towards -y.
            glm::vec3 m = height_to_normal(hy, 16, x, y, strength);
            EXPECT_NEAR(m.x, 0, 1e-6f);
            EXPECT_NEAR(m.y, -s / sqrtf(1 + s * s), 1e-5f);
        }
}

TEST(ContentBlock, FlatFacesFacingOut)
{
    MeshHolder h;
    glm::vec3 c(1, 2, 3);
    content_add_block(h.m, c, glm::vec3(0.3f, 0.2f, 0.4f), 0.8f, 0.7f, 0.05f, ROBOT_STRIPE_U,
                      MAT_ROBOT_PAINT);
    EXPECT_EQ(h.m.index_count / 3, 6 * 2 + 12 * 2 + 8); // faces, edge strips, corners
    for (int i = 0; i < h.m.index_count; i += 3) {
        const Vertex* v[3];
        for (int k = 0; k < 3; ++k) v[k] = &h.m.vertices[h.m.indices[i + k]];
        glm::vec3 n = glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
        glm::vec3 centroid = (v[0]->position + v[1]->position + v[2]->position) / 3.0f;
        EXPECT_GT(glm::dot(n, centroid - c), 0) << i; // counter-clockwise from outside
        EXPECT_GT(glm::dot(glm::normalize(n), v[0]->normal), 0.999f);
    }
    for (int i = 0; i < h.m.vertex_count; ++i) {
        EXPECT_LT(fabsf(glm::dot(h.m.vertices[i].tangent, h.m.vertices[i].normal)), 1e-4f);
        EXPECT_GE(h.m.vertices[i].uv.x, 0);
        EXPECT_LE(h.m.vertices[i].uv.x, 1.0001f);
    }
}

TEST(ContentMesh, TransformKeepsFramesOrthonormal)
{
    MeshHolder h;
    SweepDesc d = sweep_desc(8, 4, 0.3f, false);
    sweep_generate(h.m, d);
    float c = cosf(0.7f), s = sinf(0.7f);
    mesh_transform(h.m, 0, glm::mat3(1, 0, 0, 0, c, s, 0, -s, c), glm::vec3(1, 2, 3));
    for (int i = 0; i < h.m.vertex_count; ++i) {
        EXPECT_NEAR(glm::length(h.m.vertices[i].normal), 1, 1e-4f);
        EXPECT_LT(fabsf(glm::dot(h.m.vertices[i].tangent, h.m.vertices[i].normal)), 1e-3f);
    }
}
