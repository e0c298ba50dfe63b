// Content: texture statistics that catch a broken generator, and the PRNG.
#include "content/content.h"
#include <algorithm>
#include <gtest/gtest.h>
#include <string.h>
#include <vector>

namespace {

const int N = TEXTURE_SIZE;

struct Maps {
    unsigned char* albedo;
    unsigned char* surface;
    unsigned char* normal;
    explicit Maps(int material)
        : albedo(new unsigned char[4 * N * N]), surface(new unsigned char[4 * N * N]),
          normal(new unsigned char[4 * N * N])
    {
        content_generate_texture(material, albedo, surface, normal);
    }
    ~Maps()
    {
        delete[] albedo;
        delete[] surface;
        delete[] normal;
    }
    int height(int x, int y) const
    {
        return surface[4 * (((y & (N - 1)) * N) + (x & (N - 1))) + 2];
    }
};

} // namespace

TEST(ContentRng, SeededAndReproducible)
{
    Rng a, b, c;
    rng_seed(a, 1234);
    rng_seed(b, 1234);
    rng_seed(c, 1235);
    int differ = 0;
    for (int i = 0; i < 1000; ++i) {
        unsigned x = rng_next(a);
        EXPECT_EQ(x, rng_next(b));
        differ += x != rng_next(c);
        EXPECT_NE(x, 0u);
    }
    EXPECT_GT(differ, 990);
    // Integer only: the same numbers on every platform.
    rng_seed(a, 1);
    EXPECT_EQ(a.state, hash_u32(1) | 1);
    unsigned s = a.state;
    s ^= s << 13, s ^= s >> 17, s ^= s << 5;
    EXPECT_EQ(rng_next(a), s);
    EXPECT_EQ(hash_u32(0), 0u);
    // Golden values: integer maths, the same on every platform and compiler.
    EXPECT_EQ(hash_u32(1), 0x688990c0u);
    Rng g;
    rng_seed(g, 1);
    EXPECT_EQ(rng_next(g), 0x08a22ca9u);
    EXPECT_EQ(rng_next(g), 0xebd26c72u);
    // rng_float in [0, 1) with a sensible mean.
    rng_seed(a, 99);
    double sum = 0;
    for (int i = 0; i < 10000; ++i) {
        float f = rng_float(a);
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
        sum += f;
    }
    EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}

TEST(ContentTexture, GenerationIsDeterministic)
{
    for (int m = 0; m < MATERIAL_COUNT; m += 3) {
        Maps a(m), b(m);
        EXPECT_EQ(memcmp(a.albedo, b.albedo, 4 * N * N), 0) << m;
        EXPECT_EQ(memcmp(a.surface, b.surface, 4 * N * N), 0) << m;
        EXPECT_EQ(memcmp(a.normal, b.normal, 4 * N * N), 0) << m;
    }
}

TEST(ContentTexture, TreadPlatePeriodicAndMirroredOnAlternateRows)
{
    Maps t(MAT_TREAD_PLATE);
    const int P = TREAD_PERIOD;
    ASSERT_EQ(N % (2 * P), 0); // whole pairs of rows: the texture tiles
    int raised = 0, asymmetric = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int h = t.height(x, y);
            ASSERT_EQ(h, t.height(x + P, y)) << x << "," << y;     // period P along x
            ASSERT_EQ(h, t.height(x, y + 2 * P)) << x << "," << y; // period 2P along y
            int lx = x % P, mirrored = x - lx + (P - 1 - lx);
            ASSERT_EQ(h, t.height(mirrored, y + P)) << x << "," << y; // next row: mirrored in x
            raised += h > 128;
            asymmetric += h != t.height(x, y + P);
        }
    // The lenses cover a plausible share, and mirroring actually changes the pattern.
    EXPECT_GT(raised, N * N / 50);
    EXPECT_LT(raised, N * N / 4);
    EXPECT_GT(asymmetric, N * N / 50);
    // Highly metallic; the normal map is not flat; wear varies the roughness.
    long metal = 0;
    int rough_lo = 255, rough_hi = 0, tilted = 0;
    for (int i = 0; i < N * N; ++i) {
        metal += t.surface[4 * i];
        rough_lo = glm::min(rough_lo, (int)t.surface[4 * i + 1]);
        rough_hi = glm::max(rough_hi, (int)t.surface[4 * i + 1]);
        tilted += t.normal[4 * i + 2] < 250;
    }
    EXPECT_GT(metal / (N * N), 200);
    EXPECT_GT(rough_hi - rough_lo, 80);
    EXPECT_GT(tilted, N * N / 50);
}

TEST(ContentTexture, BrickMortarFractionAndPits)
{
    Maps b(MAT_BRICK);
    int mortar = 0, interior = 0, pitted = 0;
    long rough = 0, metal = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            int i = y * N + x, h = b.height(x, y);
            mortar += h < 64;
            rough += b.surface[4 * i + 1];
            metal += b.surface[4 * i];
            // Texels well inside a brick (the layout: rows of BRICK_HEIGHT, odd rows shifted).
            int row = y / BRICK_HEIGHT, sx = x + ((row & 1) ? BRICK_WIDTH / 2 : 0);
            int lx = sx % BRICK_WIDTH, ly = y % BRICK_HEIGHT;
            if (lx > 8 && lx < BRICK_WIDTH - 8 && ly > 8 && ly < BRICK_HEIGHT - 8) {
                ++interior;
                pitted += h < 150;
            }
        }
    // Mortar: joints of 4 texels around 128 x 32 bricks, plus the bevels: 15-25 %.
    float fraction = (float)mortar / (N * N);
    EXPECT_GT(fraction, 0.12f);
    EXPECT_LT(fraction, 0.26f);
    // Pits on the brick faces: present, but a small share.
    EXPECT_GT(pitted, interior / 200);
    EXPECT_LT(pitted, interior / 5);
    // High roughness, low metalness.
    EXPECT_GT(rough / (N * N), 200);
    EXPECT_LT(metal / (N * N), 20);
    // Colour varies brick to brick: red channel at the centres of two rows of bricks.
    int lo = 255, hi = 0;
    for (int k = 0; k < 8; ++k) {
        int x = (k % 4) * BRICK_WIDTH + BRICK_WIDTH / 2 + ((k / 4) & 1 ? BRICK_WIDTH / 2 : 0);
        int y = (k / 4) * BRICK_HEIGHT + BRICK_HEIGHT / 2;
        int r = b.albedo[4 * ((y % N) * N + (x % N))];
        lo = glm::min(lo, r), hi = glm::max(hi, r);
    }
    EXPECT_GT(hi - lo, 10);
}

// Medians of a map channel over a region of texels (x0..x1, y0..y1 exclusive).
int median(const unsigned char* map, int channel, int x0, int x1, int y0, int y1)
{
    std::vector<int> v;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) v.push_back(map[4 * (y * N + x) + channel]);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

float mean_luminance(const unsigned char* albedo, int x0, int x1, int y0, int y1)
{
    double sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char* a = albedo + 4 * (y * N + x);
            sum += 0.2126 * a[0] + 0.7152 * a[1] + 0.0722 * a[2];
        }
    return float(sum / ((x1 - x0) * (y1 - y0)));
}

TEST(ContentTexture, RobotMaterialsHaveFlatNormalsAndDifferentPbr)
{
    int metal[3], rough[3];
    const int mats[3] = {MAT_ROBOT_PAINT, MAT_ROBOT_METAL, MAT_ROBOT_RUBBER};
    const int stripe = int(ROBOT_STRIPE_U * N) + 1;
    for (int k = 0; k < 3; ++k) {
        Maps m(mats[k]);
        for (int i = 0; i < N * N; ++i) {
            ASSERT_EQ(m.normal[4 * i + 0], 128);
            ASSERT_EQ(m.normal[4 * i + 1], 128);
            ASSERT_EQ(m.normal[4 * i + 2], 255);
        }
        // The middle of a main face.
        metal[k] = median(m.surface, 0, N / 4, N / 2, N / 4, 3 * N / 4);
        rough[k] = median(m.surface, 1, N / 4, N / 2, N / 4, 3 * N / 4);
        // The chamfer stripe has its own colour.
        int diff = 0;
        for (int c = 0; c < 3; ++c)
            diff += abs(median(m.albedo, c, N / 4, N / 2, N / 4, 3 * N / 4) -
                        median(m.albedo, c, stripe, N, N / 4, 3 * N / 4));
        EXPECT_GT(diff, 60) << k;
    }
    EXPECT_GT(metal[1], 240);      // steel: metallic
    EXPECT_LT(metal[0], 40);       // paint: dielectric
    EXPECT_LT(rough[1], rough[0]); // polished < paint < rubber
    EXPECT_LT(rough[0], rough[2]);
}

TEST(ContentTexture, RobotChamfersAreWornBrightEdgesNotOutlines)
{
    // The chamfers catch the light: worn metal, lighter and smoother than the face beside it
    // (paint: bare steel; rubber: worn grey), not a dark line.
    const int stripe = int(ROBOT_STRIPE_U * N) + 1;
    for (int material : {MAT_ROBOT_PAINT, MAT_ROBOT_RUBBER}) {
        Maps m(material);
        float face = mean_luminance(m.albedo, N / 8, 3 * N / 4, N / 8, 7 * N / 8);
        float chamfer = mean_luminance(m.albedo, stripe, N, N / 8, 7 * N / 8);
        EXPECT_GT(chamfer, face + 10) << material;
        EXPECT_LT(median(m.surface, 1, stripe, N, 0, N),
                  median(m.surface, 1, N / 8, 3 * N / 4, 0, N))
            << material;
    }
    Maps paint(MAT_ROBOT_PAINT);
    EXPECT_GT(median(paint.surface, 0, stripe, N, 0, N), 200); // bare steel, metallic
}

TEST(ContentTexture, RobotPaintWearsAtEdgesAndGrimesLow)
{
    // Paint chips to bare metal where faces meet (near the face's u and v ends) more than in
    // the middle of a face; grime settles low (small v) and darkens it.
    Maps m(MAT_ROBOT_PAINT);
    const int main_end = int(ROBOT_STRIPE_U * N);
    int edge_bare = 0, edge_total = 0, inner_bare = 0, inner_total = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < main_end; ++x) {
            float fu = (x + 0.5f) / main_end, fv = (y + 0.5f) / N;
            float e = fminf(fminf(fu, 1 - fu), fminf(fv, 1 - fv));
            bool bare = m.surface[4 * (y * N + x)] > 128;
            if (e < 0.025f) edge_bare += bare, ++edge_total;
            if (e > 0.2f) inner_bare += bare, ++inner_total;
        }
    float edge = float(edge_bare) / edge_total, inner = float(inner_bare) / inner_total;
    EXPECT_GT(edge, 0.05f);
    EXPECT_GT(edge, 4 * inner);
    float low = mean_luminance(m.albedo, 0, main_end, N / 40, N / 8);
    float high = mean_luminance(m.albedo, 0, main_end, 5 * N / 8, 7 * N / 8);
    EXPECT_LT(low, high - 5);
    printf("paint: bare at edges %.0f %%, inside %.1f %%; luminance low %.0f, high %.0f\n",
           edge * 100, inner * 100, low, high);
}

TEST(ContentTexture, VisorIsDarkGlassWithALitStrip)
{
    Maps m(MAT_ROBOT_EYE);
    const int main_end = int(ROBOT_STRIPE_U * N);
    float strip =
        mean_luminance(m.albedo, main_end / 4, 3 * main_end / 4, 15 * N / 32, 17 * N / 32);
    float glass = mean_luminance(m.albedo, main_end / 4, 3 * main_end / 4, N / 16, N / 4);
    EXPECT_GT(strip, 150);
    EXPECT_LT(glass, 60);                                       // sRGB bytes: about 0.04 linear
    EXPECT_LT(median(m.surface, 1, 0, main_end, 0, N / 4), 30); // glossy
}

TEST(ContentTexture, SurfaceOpaqueAndPackedIntoTheOtherMapsAlphas)
{
    // The renderer uploads the albedo and normal maps only: their alphas carry the surface
    // map's metalness and roughness (render/materials.h).
    for (int m = 0; m < MATERIAL_COUNT; ++m) {
        Maps t(m);
        for (int i = 0; i < N * N; i += 97) {
            ASSERT_EQ(t.surface[4 * i + 3], 255);
            ASSERT_EQ(t.albedo[4 * i + 3], t.surface[4 * i + 0]);
            ASSERT_EQ(t.normal[4 * i + 3], t.surface[4 * i + 1]);
            ASSERT_GE(t.normal[4 * i + 2], 128); // tangent-space normals face out of the surface
        }
    }
}
