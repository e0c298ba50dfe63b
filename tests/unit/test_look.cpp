// The look (issue 13), proven by numbers read back from the frame's float targets: shadows (the
// shadow scene), ambient occlusion (the corner scene), emission and the lamps' flicker, bloom's
// energy, exposure per space, the NaN / Inf marker, and the CPU parts (casters, face culling).
#include "config.h"
#include "core/intro.h"
#include "content/content.h"
#include "content/lights.h"
#include "animation/story.h"
#include "gl/gl_util.h"
#include "gl_context.h"
#include "render/aa_pass.h"
#include "render/bloom_pass.h"
#include "render/cube_faces.h"
#include "render/look.h"
#include "render/overlay_pass.h"
#include "render/post_pass.h"
#include "render/scene_pass.h"
#include "render/shadow_pass.h"
#include "render/value_check_pass.h"
#include "scenes/scene.h"
#include <EGL/egl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <string>
#include <vector>

// The test scenes' geometry (src/scenes/extra/).
extern const glm::vec3 SHADOW_SCENE_LIGHT, SHADOW_SCENE_EYE, CORNER_SCENE_BOX, CORNER_SCENE_EYE;
extern const glm::vec4 SHADOW_SCENE_SPHERE;

namespace {

void* egl_proc(const char* name) { return (void*)eglGetProcAddress(name); }

bool look_context()
{
    if (!test_gl_context()) return false;
    return gl.Clear || !gl_load(egl_proc, nullptr);
}

// The scene named `name`, initialised once per test binary (precalc is the slow part).
bool use_scene(const char* name)
{
    static std::string current;
    if (!look_context()) return false;
    if (current == name) return true;
    const Scene* scene = scene_find(name);
    if (!scene || !intro::init(*scene, 0, 0)) return false;
    current = name;
    return true;
}

// A frame's float texture (RGBA), rows bottom-up.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;
    const float* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    float luminance(int x, int y) const
    {
        const float* p = at(x, y);
        return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
    double energy() const // sum of the radiance over the pixels, per pixel area of the image
    {
        double sum = 0;
        for (size_t i = 0; i < rgba.size(); i += 4) sum += rgba[i] + rgba[i + 1] + rgba[i + 2];
        return sum;
    }
};

Image read_texture(unsigned texture, int width, int height)
{
    Image image;
    image.width = width, image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.GetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, int(image.rgba.size() * sizeof(float)),
                       image.rgba.data());
    return image;
}

// Renders instant `time` of the current scene at width x height into an RGBA8 target (read
// back into `display` if given, rows bottom-up) and returns the HDR target.
Image render(float time, int width, int height, std::vector<unsigned char>* display = nullptr)
{
    RenderTarget target = gl_render_target(GL_RGBA8, width, height, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    Viewport all = {0, 0, width, height};
    intro::frame(time, all);
    if (display) {
        display->resize(size_t(width) * height * 4);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, display->data());
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
    const FrameTargets& t = intro::frame_targets();
    return read_texture(t.hdr.color, t.hdr.width, t.hdr.height);
}

// Where world point `p` lands in a width x height image seen with `frame`'s camera (pixel
// coordinates, y up as GL's rows).
glm::vec2 project_with(const FrameInputs& frame, glm::vec3 p, int width, int height)
{
    glm::mat4 vp =
        glm::perspective(frame.fov_y, float(width) / height, frame.near_plane, frame.far_plane) *
        frame.view;
    glm::vec4 c = vp * glm::vec4(p, 1);
    return (glm::vec2(c) / c.w * 0.5f + 0.5f) * glm::vec2(width, height);
}

} // namespace

namespace {

FrameInputs inputs_of(const char* scene, float time)
{
    FrameInputs frame;
    scene_find(scene)->evaluate(time, frame);
    return frame;
}

// The point of the plane y = 0 that pixel (x, y) (its centre) sees.
glm::vec3 floor_point(const FrameInputs& frame, int x, int y, int width, int height)
{
    glm::mat4 vp =
        glm::perspective(frame.fov_y, float(width) / height, frame.near_plane, frame.far_plane) *
        frame.view;
    glm::mat4 inverse = glm::inverse(vp);
    glm::vec2 ndc((x + 0.5f) / width * 2 - 1, (y + 0.5f) / height * 2 - 1);
    glm::vec4 a = inverse * glm::vec4(ndc, -1, 1), b = inverse * glm::vec4(ndc, 1, 1);
    glm::vec3 from = glm::vec3(a) / a.w, to = glm::vec3(b) / b.w;
    return from + (to - from) * (from.y / (from.y - to.y));
}

// Whether the segment from `p` to the light passes through the sphere (the geometric shadow).
bool in_shadow(glm::vec3 p, glm::vec3 light, glm::vec4 sphere)
{
    glm::vec3 d = light - p, m = p - glm::vec3(sphere);
    float a = glm::dot(d, d), b = glm::dot(m, d), c = glm::dot(m, m) - sphere.w * sphere.w;
    float disc = b * b - a * c;
    if (disc < 0) return false;
    float t = (-b - sqrtf(disc)) / a;
    return t > 0 && t < 1;
}

// Renders the shadow scene three ways: as it is (lit), with the shadow cubes left out
// (unshadowed), with the light off (the image based light alone).
struct ShadowRenders {
    Image lit, unshadowed, ambient;
    FrameInputs frame;
};
const int SHADOW_W = 640, SHADOW_H = 360;

const ShadowRenders& shadow_renders()
{
    static ShadowRenders r;
    static bool done = false;
    if (done) return r;
    done = true;
    if (!use_scene("shadow")) return r;
    r.lit = render(0, SHADOW_W, SHADOW_H);
    World& world = intro::the_world();
    int lights = world.shadow_light_count;
    world.shadow_light_count = 0;
    r.unshadowed = render(0, SHADOW_W, SHADOW_H);
    world.shadow_light_count = lights;
    r.ambient = render(1, SHADOW_W, SHADOW_H);
    r.frame = inputs_of("shadow", 0);
    return r;
}

// The shadow's share at pixel i: 0 lit, 1 fully shadowed (the direct term's share removed).
float shadow_share(const ShadowRenders& r, int x, int y)
{
    float lit = r.lit.luminance(x, y), open = r.unshadowed.luminance(x, y),
          ambient = r.ambient.luminance(x, y);
    return open - ambient > 1e-6f ? (open - lit) / (open - ambient) : 0;
}

// World metres per shadow-map texel at `p` seen from the light (a cube face spans 90 degrees:
// at distance d its texel is about 2 d / SHADOW_SIZE across, wider towards the face's edges).
float shadow_texel(glm::vec3 p, glm::vec3 light)
{
    glm::vec3 d = glm::abs(p - light);
    return 2 * glm::max(d.x, glm::max(d.y, d.z)) / SHADOW_SIZE;
}

} // namespace

TEST(LookShadow, UmbraSitsWhereTheGeometryCastsIt)
{
    ASSERT_TRUE(use_scene("shadow"));
    const ShadowRenders& r = shadow_renders();
    // The geometric shadow (the floor points whose ray to the light meets the sphere) against
    // the rendered one (shadowed by more than half): their centroids and their overlap.
    glm::dvec2 geometric(0), rendered(0);
    int n_geometric = 0, n_rendered = 0, both = 0, either = 0;
    for (int y = 0; y < SHADOW_H; ++y)
        for (int x = 0; x < SHADOW_W; ++x) {
            glm::vec3 p = floor_point(r.frame, x, y, SHADOW_W, SHADOW_H);
            bool g = in_shadow(p, SHADOW_SCENE_LIGHT, SHADOW_SCENE_SPHERE);
            // (the sphere itself hides part of the floor from the camera: only floor pixels)
            if (glm::length(glm::vec2(p.x, p.z) -
                            glm::vec2(SHADOW_SCENE_SPHERE.x, SHADOW_SCENE_SPHERE.z)) <
                SHADOW_SCENE_SPHERE.w * 1.2f)
                continue;
            bool s = shadow_share(r, x, y) > 0.5f;
            if (g) geometric += glm::dvec2(p.x, p.z), ++n_geometric;
            if (s) rendered += glm::dvec2(p.x, p.z), ++n_rendered;
            both += g && s, either += g || s;
        }
    ASSERT_GT(n_geometric, 500);
    ASSERT_GT(n_rendered, 500);
    geometric /= n_geometric, rendered /= n_rendered;
    glm::vec3 centre(geometric.x, 0, geometric.y);
    float texel = shadow_texel(centre, SHADOW_SCENE_LIGHT);
    float off = float(glm::length(geometric - rendered));
    printf("[ shadow ] umbra centroid off by %.4f m = %.2f shadow texels (%.4f m each); overlap "
           "%.3f\n",
           off, off / texel, texel, double(both) / either);
    EXPECT_LE(off, 2 * texel);
    // (the umbra is about 10 texels across; the PCF blurs its edge over about 4, the half-way
    // contour within a texel of the geometric one: an overlap of 1 - 2 / 10 at worst)
    EXPECT_GE(double(both) / either, 0.85);
}

TEST(LookShadow, LitAndShadowedLevelsMatchTheDirectTermsShare)
{
    ASSERT_TRUE(use_scene("shadow"));
    const ShadowRenders& r = shadow_renders();
    // Deep in the umbra only the image based light remains; far from it the shadow takes
    // nothing. Both as ratios of the renders without the shadow or without the light.
    double worst_umbra = 0, worst_lit = 0, umbra_ratio = 0, direct_share = 0;
    int umbra = 0, lit = 0;
    for (int y = 0; y < SHADOW_H; ++y)
        for (int x = 0; x < SHADOW_W; ++x) {
            glm::vec3 p = floor_point(r.frame, x, y, SHADOW_W, SHADOW_H);
            float texel = shadow_texel(p, SHADOW_SCENE_LIGHT);
            // Inside by a margin of the PCF kernel's reach, or outside by it, in all four
            // directions along the floor.
            int inside = 0, outside = 0;
            for (int k = 0; k < 4; ++k) {
                glm::vec3 o =
                    glm::vec3(k & 1 ? 1 : -1, 0, k & 2 ? 1 : -1) * (texel * (SHADOW_SOFTNESS + 2));
                bool s = in_shadow(p + o, SHADOW_SCENE_LIGHT, SHADOW_SCENE_SPHERE);
                inside += s, outside += !s;
            }
            if (glm::length(glm::vec2(p.x, p.z)) < SHADOW_SCENE_SPHERE.w * 1.2f) continue;
            float l = r.lit.luminance(x, y), a = r.ambient.luminance(x, y),
                  o = r.unshadowed.luminance(x, y);
            if (inside == 4 && in_shadow(p, SHADOW_SCENE_LIGHT, SHADOW_SCENE_SPHERE)) {
                worst_umbra = fmax(worst_umbra, fabs(l / a - 1));
                umbra_ratio += l / o, direct_share += 1 - a / o, ++umbra;
            } else if (outside == 4) {
                worst_lit = fmax(worst_lit, fabs(l / o - 1));
                ++lit;
            }
        }
    ASSERT_GT(umbra, 200);
    ASSERT_GT(lit, 10000);
    printf("[ shadow ] umbra: shadowed / unshadowed %.4f, image based share %.4f (direct %.4f); "
           "worst |umbra / ambient - 1| %.4f over %d px, worst |lit / unshadowed - 1| %.5f over "
           "%d px\n",
           umbra_ratio / umbra, 1 - direct_share / umbra, direct_share / umbra, worst_umbra, umbra,
           worst_lit, lit);
    EXPECT_LE(worst_umbra, 0.01);
    EXPECT_LE(worst_lit, 0.002); // no acne, no light leaking away in the open
}

TEST(LookShadow, PenumbraOfTheStatedWidthAndNoAcne)
{
    ASSERT_TRUE(use_scene("shadow"));
    const ShadowRenders& r = shadow_renders();
    // Along the floor, from the umbra's centre away from the light and towards it: where the
    // shadow's share falls from 90 % to 10 %. PCF: four taps at +-SHADOW_SOFTNESS texels in the
    // receiver's plane, each a bilinear 2x2 comparison, so a sharp edge is spread over about
    // 2 SHADOW_SOFTNESS + 1 texels (10-90 %: 80 % of a box that wide). A constant angle seen
    // from the light, whatever the occluder's distance (PCF, not PCSS).
    glm::vec3 c(-0.5f, 0, -0.25f); // near the umbra's centre (the previous test finds it)
    glm::vec3 away =
        glm::normalize(glm::vec3(c.x - SHADOW_SCENE_LIGHT.x, 0, c.z - SHADOW_SCENE_LIGHT.z));
    glm::vec3 side(-away.z, 0, away.x);
    // (not towards the light: that edge lies under the sphere, as the camera above sees it)
    const glm::vec3 dirs[3] = {away, side, -side};
    FrameInputs frame = r.frame;
    glm::mat4 vp = glm::perspective(frame.fov_y, float(SHADOW_W) / SHADOW_H, frame.near_plane,
                                    frame.far_plane) *
                   frame.view;
    for (const glm::vec3& dir : dirs) {
        // March out in steps of a millimetre, sampling the nearest pixel.
        float at90 = -1, at10 = -1;
        glm::vec3 edge_point(0);
        for (float s = 0; s < 3 && at10 < 0; s += 0.001f) {
            glm::vec3 p = c + dir * s;
            glm::vec4 q = vp * glm::vec4(p, 1);
            glm::vec2 px = (glm::vec2(q) / q.w * 0.5f + 0.5f) * glm::vec2(SHADOW_W, SHADOW_H);
            int x = int(px.x), y = int(px.y);
            if (x < 0 || y < 0 || x >= SHADOW_W || y >= SHADOW_H) break;
            if (glm::length(glm::vec2(p.x, p.z)) < SHADOW_SCENE_SPHERE.w * 1.2f) continue;
            float share = shadow_share(r, x, y);
            if (at90 < 0 && share < 0.9f) at90 = s;
            if (at90 >= 0 && share < 0.1f) at10 = s, edge_point = p;
        }
        ASSERT_GT(at10, 0) << "no edge found";
        float texel = shadow_texel(edge_point, SHADOW_SCENE_LIGHT);
        // The taps' square lies in the floor (its side 2 SHADOW_SOFTNESS texels of the
        // distance, scene.frag); the bilinear texel is the map's, stretched along the floor
        // where the floor tilts away from the light.
        glm::vec3 to_light = SHADOW_SCENE_LIGHT - edge_point;
        float tap_texel = glm::length(to_light) * 2 / SHADOW_SIZE;
        to_light = glm::normalize(to_light);
        float stretch = 1 / sqrtf(1 - glm::dot(dir, to_light) * glm::dot(dir, to_light));
        float stated = 0.8f * (2 * SHADOW_SOFTNESS * tap_texel + texel * stretch);
        float measured = at10 - at90;
        printf("[ shadow ] penumbra 90-10 %% along (%+.2f, %+.2f): %.4f m; stated %.4f m "
               "(%.1f texels of %.4f m)\n",
               dir.x, dir.z, measured, stated, measured / texel, texel);
        EXPECT_GT(measured, 0.4f * stated);
        EXPECT_LT(measured, 2.0f * stated + 0.01f); // (+ a pixel's footprint, about 7 mm)
    }
}

TEST(LookOcclusion, CornerAndBoxFootDarkerNeverBrighter)
{
    ASSERT_TRUE(use_scene("corner"));
    const int W = 640, H = 360;
    Image on = render(0, W, H);
    World& world = intro::the_world();
    unsigned volume = world.occlusion;
    world.occlusion = 0;
    Image off = render(0, W, H);
    world.occlusion = volume;
    FrameInputs frame = inputs_of("corner", 0);
    // Never brighter, anywhere.
    float brightest = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (off.luminance(x, y) > 1e-5f)
                brightest = fmaxf(brightest, on.luminance(x, y) / off.luminance(x, y));
    auto ratio = [&](glm::vec3 p) {
        glm::vec2 px = project_with(frame, p, W, H);
        EXPECT_TRUE(px.x >= 0 && px.y >= 0 && px.x < W && px.y < H) << p.x << " " << p.z;
        int x = glm::clamp(int(px.x), 0, W - 1), y = glm::clamp(int(px.y), 0, H - 1);
        return on.luminance(x, y) / off.luminance(x, y);
    };
    float open = ratio(glm::vec3(2.6f, 0, 0.9f)); // a metre from the walls and the box
    float corner = ratio(glm::vec3(0.08f, 0, 0.08f));
    float wall_foot = ratio(glm::vec3(0.08f, 0, 2.5f)); // along one wall, away from the box
    glm::vec3 b = CORNER_SCENE_BOX;
    float box_foot = ratio(glm::vec3(b.x + 0.38f, 0, b.z)); // 8 cm from the box's face
    printf("[ occlusion ] with / without: open floor %.3f, corner %.3f, foot of a wall %.3f, foot "
           "of the box %.3f; brightest %.5f\n",
           open, corner, wall_foot, box_foot, brightest);
    EXPECT_LE(brightest, 1 + 1e-4f);
    EXPECT_GE(open, 0.95f);
    // The stated ranges (8 cm out): the corner keeps 30-65 % of its image based light, the foot
    // of a wall 45-85 %, of the box 35-85 %; the corner darkest of the three.
    EXPECT_GE(corner, 0.3f);
    EXPECT_LE(corner, 0.65f);
    EXPECT_LT(corner, wall_foot);
    EXPECT_GE(wall_foot, 0.45f);
    EXPECT_LE(wall_foot, 0.85f);
    EXPECT_GE(box_foot, 0.35f);
    EXPECT_LE(box_foot, 0.85f);
}

TEST(LookEmission, LampsDarkWhileOffAndFlickerAtTheStart)
{
    const Light* lights = light_table();
    const Light& first = lights[ROOM_LIGHT_COUNT]; // the corridor's nearest lamp
    EXPECT_EQ(light_emission(first, 0), 0.f);
    EXPECT_FLOAT_EQ(light_emission(first, 2 * first.intensity),
                    2 * light_emission(first, first.intensity));
    // Its level: nothing before it switches on, a start that drops out at least once, then on.
    EXPECT_EQ(light_level(first, first.on_time - 0.01f), 0.f);
    int on = 0, off = 0;
    for (float t = first.on_time + 0.005f; t < first.on_time + LIGHT_FLICKER; t += 0.01f) {
        float level = light_level(first, t);
        EXPECT_TRUE(level == 0 || level == first.intensity);
        on += level > 0, off += level == 0;
    }
    EXPECT_GT(on, 0);
    EXPECT_GT(off, 0);
    EXPECT_EQ(light_level(first, first.on_time + LIGHT_FLICKER + 0.01f), first.intensity);
    EXPECT_EQ(light_level(lights[0], 0), lights[0].intensity); // the room's: on from the start

    // In the frame: the lamp's panel as the robot sees it, dark at 22 s, and glowing at 26 s,
    // seen over the robot's shoulder through the doorway (the HDR radiance at its centre's
    // pixel).
    ASSERT_TRUE(use_scene("intro"));
    const int W = 640, H = 360;
    glm::vec3 panel =
        first.position + glm::vec3(0, 0.2f - 2 * light_fixture_half(first.fixture).y, 0);
    float radiance[2];
    const float times[2] = {22, 26};
    for (int k = 0; k < 2; ++k) {
        Image hdr = render(times[k], W, H);
        glm::vec2 px = project_with(inputs_of("intro", times[k]), panel, W, H);
        ASSERT_TRUE(px.x > 0 && px.y > 0 && px.x < W && px.y < H);
        radiance[k] = hdr.luminance(int(px.x), int(px.y));
    }
    float glow = light_emission(first, first.intensity) * LAMP_DIFFUSER_ALBEDO;
    printf("[ emission ] first corridor lamp: %.4f at 22 s (off), %.2f at 26 s (its glow %.1f)\n",
           radiance[0], radiance[1], glow);
    EXPECT_LT(radiance[0], 0.05f);
    EXPECT_GT(radiance[1], 0.6f * glow); // (the panel's mip mixes in some of its dark rim)
}

TEST(LookEmission, VisorGlowsInTheRobotsView)
{
    glm::mat4 joints[JOINT_COUNT];
    for (glm::mat4& j : joints) j = glm::mat4(1);
    EXPECT_FLOAT_EQ(look_visor_glow(rig_eye(), joints), 1);
    EXPECT_FLOAT_EQ(look_visor_glow(rig_eye() + glm::vec3(0, 0, 1.5f), joints), 0);
    // The intro takes the story's visor track: full in the robot's view (22 s), dimmer while
    // the camera circles (2 s), the same value as the story's at each instant.
    ASSERT_TRUE(use_scene("intro"));
    EXPECT_GT(inputs_of("intro", 22).visor_glow, 0.99f);
    EXPECT_LT(inputs_of("intro", 2).visor_glow, 0.5f);
    for (float t : {0.f, 2.f, 14.f, 22.f, 46.f, 79.f}) {
        StoryFrame story;
        story_evaluate(t, story);
        EXPECT_EQ(inputs_of("intro", t).visor_glow, story.direction.visor) << t;
    }
}

TEST(LookBloom, AddsNoEnergy)
{
    ASSERT_TRUE(use_scene("intro"));
    const int W = 640, H = 360;
    Image hdr = render(34, W, H); // the lamps on, highlights
    const FrameTargets& t = intro::frame_targets();
    Image glow = read_texture(t.bloom_up[0].color, t.bloom_up[0].width, t.bloom_up[0].height);
    // The post pass's mix, on the CPU: the glow read bilinearly (clamped) at each pixel's
    // centre, mixed in with BLOOM_STRENGTH.
    double before = hdr.energy(), glow_energy = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float u = (x + 0.5f) / W * glow.width - 0.5f, v = (y + 0.5f) / H * glow.height - 0.5f;
            int x0 = int(floorf(u)), y0 = int(floorf(v));
            float fu = u - x0, fv = v - y0;
            for (int c = 0; c < 3; ++c) {
                float s = 0;
                for (int k = 0; k < 4; ++k) {
                    int xi = glm::clamp(x0 + (k & 1), 0, glow.width - 1);
                    int yi = glm::clamp(y0 + (k >> 1), 0, glow.height - 1);
                    s += glow.at(xi, yi)[c] * (k & 1 ? fu : 1 - fu) * (k >> 1 ? fv : 1 - fv);
                }
                glow_energy += s;
            }
        }
    double after = (1 - BLOOM_STRENGTH) * before + BLOOM_STRENGTH * glow_energy;
    printf("[ bloom ] HDR radiance summed %.1f, its glow %.1f (%+.2f %%), mixed %.1f (%+.3f %%)\n",
           before, glow_energy, 100 * (glow_energy / before - 1), after,
           100 * (after / before - 1));
    EXPECT_NEAR(after / before, 1, 0.01);
    EXPECT_NEAR(glow_energy / before, 1, 0.05); // the chain itself: only the borders' clamping
}

TEST(LookExposure, KeysAndTheBeatsNearMidGrey)
{
    glm::vec3 forward(0, 0, 1);
    EXPECT_FLOAT_EQ(look_exposure(glm::vec3(0, 1.5f, -2), -forward, 0), EXPOSURE_ROOM);
    EXPECT_NEAR(look_exposure(glm::vec3(0, 1.5f, 20), forward, 1), EXPOSURE_CORRIDOR_LIT, 1e-5f);
    EXPECT_NEAR(look_exposure(glm::vec3(0, 1.5f, 20), forward, 0), EXPOSURE_CORRIDOR_DARK, 1e-5f);
    // From the room, looking into the lit corridor: between the two.
    float doorway = look_exposure(glm::vec3(0, 1.9f, 0), forward, 1);
    EXPECT_LT(doorway, fmaxf(EXPOSURE_ROOM, EXPOSURE_CORRIDOR_LIT));
    EXPECT_GT(doorway, fminf(EXPOSURE_ROOM, EXPOSURE_CORRIDOR_LIT));
    // The beats' log-average luminance after exposure: near mid-grey (0.18), neither murky nor
    // washed out: within a factor 3 of it, the dark doorway of the robot's first view (22 s) a
    // factor 5 below at most.
    ASSERT_TRUE(use_scene("intro"));
    const StoryBeat* beats;
    int count = story_beats(&beats);
    for (int b = 0; b < count; ++b) {
        Image hdr = render(beats[b].time, 320, 180);
        double log_sum = 0;
        for (int y = 0; y < hdr.height; ++y)
            for (int x = 0; x < hdr.width; ++x) log_sum += log(hdr.luminance(x, y) + 1e-4);
        double average = exp(log_sum / (hdr.width * hdr.height));
        float exposure = inputs_of("intro", beats[b].time).exposure;
        printf("[ exposure ] %-16s %5.1f s: log-average %.4f x exposure %.2f = %.3f\n",
               beats[b].name, beats[b].time, average, exposure, average * exposure);
        bool dark = !strcmp(beats[b].name, "robot_view_dark");
        EXPECT_GT(average * exposure, 0.18 / (dark ? 5 : 3)) << beats[b].name;
        EXPECT_LT(average * exposure, 0.18 * 3) << beats[b].name;
    }
}

// The look's passes run by hand, as intro::frame runs them, with `passes_off` set (the edit
// mode's switches; intro::frame leaves them 0): the HDR target and the displayed bytes.
struct SwitchedFrame {
    Image hdr;
    std::vector<unsigned char> display;
};
SwitchedFrame render_switched(const char* scene, float time, unsigned passes_off, int width,
                              int height)
{
    static FrameTargets targets; // (kept: the targets are allocated once for the size)
    FrameInputs frame = inputs_of(scene, time);
    frame.passes_off = passes_off;
    frame.music_time = time; // (as intro::frame sets it: the grain's seed)
    RenderTarget out = gl_render_target(GL_RGBA8, width, height, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, out.framebuffer);
    Viewport all = {0, 0, width, height};
    frame_targets_prepare(targets, all);
    const World& world = intro::the_world();
    shadow_pass(world, frame, targets);
    scene_pass(world, frame, targets);
    bloom_pass(world, frame, targets);
    post_pass(world, frame, targets);
    aa_pass(world, frame, targets);
    overlay_pass(world, frame, targets);
    SwitchedFrame r;
    r.display.resize(size_t(width) * height * 4);
    gl.BindFramebuffer(GL_FRAMEBUFFER, out.framebuffer);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, r.display.data());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(out);
    r.hdr = read_texture(targets.hdr.color, targets.hdr.width, targets.hdr.height);
    return r;
}

// Pixels whose displayed colour differs by more than `by` in some channel.
int pixels_differing(const SwitchedFrame& a, const SwitchedFrame& b, int by)
{
    int n = 0;
    for (size_t i = 0; i < a.display.size(); i += 4)
        n += abs(a.display[i] - b.display[i]) > by ||
             abs(a.display[i + 1] - b.display[i + 1]) > by ||
             abs(a.display[i + 2] - b.display[i + 2]) > by;
    return n;
}

TEST(LookSwitches, EachPassOffBitTakesItsEffectOutAndNothingElse)
{
    // 46 s: the robot walks the lit corridor (its shadows, its feet's contact darkening, the
    // lamps' glow, edges everywhere).
    ASSERT_TRUE(use_scene("intro"));
    const int W = 640, H = 360;
    const float T = 46;
    SwitchedFrame all = render_switched("intro", T, 0, W, H);
    // (the same frame as intro::frame draws: the passes by hand are the pass list)
    std::vector<unsigned char> reference;
    render(T, W, H, &reference);
    int same = 0;
    for (size_t i = 0; i < reference.size(); ++i) same += reference[i] == all.display[i];
    EXPECT_EQ(same, int(reference.size()));
    // Shadows and occlusion only ever take light away: with either off, no HDR pixel is darker
    // (a float16's rounding aside) and the frame holds more light.
    for (unsigned bit : {unsigned(PASS_OFF_SHADOWS), unsigned(PASS_OFF_AO)}) {
        SwitchedFrame off = render_switched("intro", T, bit, W, H);
        int darker = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                darker += off.hdr.luminance(x, y) < all.hdr.luminance(x, y) * 0.999f - 1e-4f;
        double gain = off.hdr.energy() / all.hdr.energy() - 1;
        printf("[ switches ] bit %u off: %+.2f %% radiance, %d pixels darker\n", bit, 100 * gain,
               darker);
        EXPECT_EQ(darker, 0) << bit;
        EXPECT_GT(gain, 0.005) << bit;
    }
    // Bloom and AA work after the scene: the HDR target stays as it was, the display changes.
    for (unsigned bit : {unsigned(PASS_OFF_BLOOM), unsigned(PASS_OFF_AA)}) {
        SwitchedFrame off = render_switched("intro", T, bit, W, H);
        int hdr_same = 0;
        for (size_t i = 0; i < all.hdr.rgba.size(); ++i)
            hdr_same += all.hdr.rgba[i] == off.hdr.rgba[i];
        EXPECT_EQ(hdr_same, int(all.hdr.rgba.size())) << bit;
        int changed = pixels_differing(all, off, 2);
        printf("[ switches ] bit %u off: %d of %d pixels change by more than 2\n", bit, changed,
               W * H);
        EXPECT_GT(changed, W * H / 200) << bit;
        // AA blends where the luma steps only, not the whole picture (at 46 s the tread
        // plate's bumps and the grain on them make that about a quarter of the frame).
        if (bit == PASS_OFF_AA) EXPECT_LT(changed, W * H / 2);
    }
}

TEST(LookShadowPass, PicksTheLightsThatLightTheRobotMost)
{
    glm::vec4 lights[5] = {
        {0, 3, 0, 10}, {0, 3, 5, 10}, {0, 3, 2, 0}, {0, 3, -1, 10}, {9, 3, 0, 50}};
    int picked[SHADOW_CASTERS];
    int n = shadow_pick_casters(lights, 5, glm::vec3(0, 1, 0), picked);
    ASSERT_EQ(n, glm::min(SHADOW_CASTERS, 4)); // the light that is off never
    EXPECT_EQ(picked[0], 0);                   // 10 / 4
    if (n > 1) EXPECT_EQ(picked[1], 3);        // 10 / 5
    if (n > 2) EXPECT_EQ(picked[2], 4);        // 50 / 85 beats 10 / 29
    glm::mat4 joints[JOINT_COUNT];
    for (glm::mat4& j : joints) j = glm::translate(glm::mat4(1), glm::vec3(0, 0, 7));
    glm::vec4 bounds = shadow_robot_bounds(joints);
    EXPECT_EQ(glm::vec3(bounds), glm::vec3(0, 1, 7)); // the pelvis, carried
}

TEST(LookShadowPass, FaceCullingNeverMissesAFaceThatSeesTheSphere)
{
    // Brute force: a face sees the sphere if any of its points projects into the face's
    // frustum (sampled on the sphere's surface and centre).
    unsigned seed = 7;
    int culled = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        auto next = [&]() { return (seed = seed * 1664525u + 1013904223u) / 4294967296.f; };
        glm::vec3 c(next() * 8 - 4, next() * 8 - 4, next() * 8 - 4);
        float r = 0.2f + next() * 1.5f;
        for (int face = 0; face < CUBE_FACE_COUNT; ++face) {
            glm::mat4 vp = cube_face_view_projection(face, glm::vec3(0), 0.05f, 100);
            bool seen = false;
            for (int k = 0; k < 200 && !seen; ++k) {
                glm::vec3 d(next() * 2 - 1, next() * 2 - 1, next() * 2 - 1);
                glm::vec3 p = k ? c + glm::normalize(d) * r * next() : c;
                glm::vec4 q = vp * glm::vec4(p, 1);
                seen = q.w > 0 && fabsf(q.x) <= q.w && fabsf(q.y) <= q.w;
            }
            bool kept = shadow_face_sees(face, c, r);
            culled += !kept;
            if (seen) ASSERT_TRUE(kept) << "face " << face << " trial " << trial;
        }
    }
    EXPECT_GT(culled, 2000); // and it does cull
}

TEST(LookValueCheck, FindsNanInfNegativeAndHugeAndMarksThem)
{
    ASSERT_TRUE(look_context());
    const int W = 8, H = 8;
    std::vector<float> texels(W * H * 4, 0.5f);
    float nan = std::numeric_limits<float>::quiet_NaN(),
          inf = std::numeric_limits<float>::infinity();
    texels[0 * 4 + 1] = nan;
    texels[5 * 4 + 0] = inf;
    texels[9 * 4 + 2] = -0.25f;
    texels[17 * 4 + 0] = 2e4f;
    texels[18 * 4 + 1] = -inf; // (infinite and negative: counted twice)
    unsigned texture = gl_texture_2d(GL_RGBA16F, W, H, 1, false);
    auto upload = (PFNGLTEXTURESUBIMAGE2DPROC)eglGetProcAddress("glTextureSubImage2D");
    ASSERT_TRUE(upload);
    upload(texture, 0, 0, 0, W, H, GL_RGBA, GL_FLOAT, texels.data());
    value_check_take();
    value_check_texture(texture, W, H);
    ValueCounts c = value_check_take();
    EXPECT_EQ(c.nan, 1u);
    EXPECT_EQ(c.inf, 2u);
    EXPECT_EQ(c.negative, 2u);
    EXPECT_EQ(c.huge, 2u); // (+inf is above 10^4 too)
    Image marked = read_texture(texture, W, H);
    EXPECT_EQ(marked.at(0, 0)[1], 0.f); // painted magenta
    EXPECT_EQ(marked.at(0, 0)[0], 100.f);
    EXPECT_EQ(marked.at(3, 0)[0], 0.5f); // the rest untouched
    gl.DeleteTextures(1, &texture);
}
