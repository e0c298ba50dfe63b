// Physically based lighting and IBL, proven by numbers: the GPU precalc and the intro's scene
// program (rendered into small float targets and read back) against CPU reference integrals
// written here, independently of the shaders.
#include "config.h"
#include "core/intro.h"
#include "gl/gl_util.h"
#include "gl_context.h"
#include "precompute/ibl.h"
#include "content/content.h"
#include "render/scene_pass.h"
#include "render/post_pass.h"
#include "scenes/scene.h"
#include <EGL/egl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <vector>

namespace {

void* egl_proc(const char* name) { return (void*)eglGetProcAddress(name); }

// The shared test context, with the GL table reloaded if another test cleared it, and the
// intro's programs compiled once.
bool pbr_context()
{
    if (!test_gl_context()) return false;
    if (!gl.Clear && gl_load(egl_proc, nullptr)) return false;
    static int programs = 0;
    if (!programs) programs = scene_pass_init() && post_pass_init() && ibl_init() ? 1 : 2;
    return programs == 1;
}

// ---- CPU reference of the split-sum table (eq. 3.2-3.4), double precision ------------------
// A midpoint grid of M x M cells in the (phi, GGX-CDF) square: every cell maps to one half
// vector; the estimator is f (n.l) / pdf(l) written out term by term (no cancellation).
void cpu_split_sum(double nv, double roughness, int m, double& scale, double& bias)
{
    const double pi = 3.14159265358979323846;
    double alpha = roughness * roughness, a2 = alpha * alpha, k = roughness * roughness / 2;
    double vx = sqrt(1 - nv * nv), vz = nv;
    double sum_scale = 0, sum_bias = 0;
    for (int i = 0; i < m; ++i) {
        double phi = 2 * pi * (i + 0.5) / m;
        for (int j = 0; j < m; ++j) {
            double u = (j + 0.5) / m;
            double cos_h = sqrt((1 - u) / (1 + (a2 - 1) * u));
            double sin_h = sqrt(1 - cos_h * cos_h);
            double hx = sin_h * cos(phi), hy = sin_h * sin(phi), hz = cos_h;
            double vh = vx * hx + vz * hz;
            double lz = 2 * vh * hz - vz; // l = 2 (v.h) h - v
            if (lz <= 0 || vh <= 0) continue;
            double d_term = 1 + (a2 - 1) * hz * hz;
            double d = a2 / (pi * d_term * d_term);
            double g = nv / (nv * (1 - k) + k) * lz / (lz * (1 - k) + k);
            double brdf_without_fresnel = d * g / (4 * nv * lz);
            double pdf = d * hz / (4 * vh);
            double fc = pow(1 - vh, 5);
            double e = brdf_without_fresnel * lz / pdf;
            sum_scale += (1 - fc) * e;
            sum_bias += fc * e;
        }
    }
    scale = sum_scale / (double(m) * m);
    bias = sum_bias / (double(m) * m);
}

std::vector<float> read_lut(unsigned lut)
{
    std::vector<float> texels(BRDF_LUT_SIZE * BRDF_LUT_SIZE * 2);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.GetTextureImage(lut, 0, GL_RG, GL_FLOAT, int(texels.size() * sizeof(float)), texels.data());
    return texels;
}

// RGBA float texels of every face of one mip, face after face.
std::vector<float> read_cube(unsigned cube, int level, int size)
{
    std::vector<float> texels(size_t(size) * size * 6 * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.GetTextureImage(cube, level, GL_RGBA, GL_FLOAT, int(texels.size() * sizeof(float)),
                       texels.data());
    return texels;
}

// A cube map whose radiance is given per texel direction.
unsigned environment_cube(int size, glm::vec3 (*radiance)(glm::vec3 direction))
{
    unsigned cube = gl_cube_map(GL_RGBA16F, size, gl_mip_count(size));
    std::vector<float> face(size_t(size) * size * 4);
    for (int f = 0; f < 6; ++f) {
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                float s = (x + 0.5f) / size * 2 - 1, t = (y + 0.5f) / size * 2 - 1;
                glm::vec3 d = f == 0   ? glm::vec3(1, -t, -s)
                              : f == 1 ? glm::vec3(-1, -t, s)
                              : f == 2 ? glm::vec3(s, 1, t)
                              : f == 3 ? glm::vec3(s, -1, -t)
                              : f == 4 ? glm::vec3(s, -t, 1)
                                       : glm::vec3(-s, -t, -1);
                glm::vec3 l = radiance(glm::normalize(d));
                float* p = &face[(size_t(y) * size + x) * 4];
                p[0] = l.x, p[1] = l.y, p[2] = l.z, p[3] = 1;
            }
        gl.TextureSubImage3D(cube, 0, 0, 0, f, size, size, 1, GL_RGBA, GL_FLOAT, face.data());
    }
    gl.GenerateTextureMipmap(cube);
    return cube;
}

glm::vec3 white(glm::vec3) { return glm::vec3(1); }
glm::vec3 constant_l(glm::vec3) { return glm::vec3(2.5f, 0.5f, 1.25f); }
glm::vec3 upper_half(glm::vec3 d) { return glm::vec3(d.y > 0 ? 1.f : 0.f); }
// White noise in direction, about one value per texel of a 64^2 cube.
glm::vec3 noise(glm::vec3 d)
{
    glm::ivec3 q = glm::ivec3(glm::floor(d * 40.f));
    unsigned h = unsigned(q.x) * 73856093u ^ unsigned(q.y) * 19349663u ^ unsigned(q.z) * 83492791u;
    h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
    return glm::vec3(float(h & 0xffff) / 65535.f);
}

// Luminance variance over each face of one mip (faces 0-5) and over the whole cube (6).
void cube_variances(unsigned cube, int level, int size, double* variance)
{
    std::vector<float> t = read_cube(cube, level, size);
    double all_sum = 0, all_sum2 = 0;
    int n = size * size;
    for (int f = 0; f < 6; ++f) {
        double sum = 0, sum2 = 0;
        for (int i = 0; i < n; ++i) {
            const float* p = &t[(size_t(f) * n + i) * 4];
            double y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sum += y;
            sum2 += y * y;
        }
        variance[f] = sum2 / n - (sum / n) * (sum / n);
        all_sum += sum;
        all_sum2 += sum2;
    }
    variance[6] = all_sum2 / (6 * n) - (all_sum / (6 * n)) * (all_sum / (6 * n));
}

// Renders `mesh` with the scene program into a size^2 RGBA32F target cleared to -1 (so that
// uncovered pixels read negative) and returns the red channel, rows bottom-up.
std::vector<float> render_red(const GpuMesh& mesh, int size, const glm::mat4& view_projection,
                              glm::vec3 eye, const Materials& materials,
                              const SceneLighting& lighting)
{
    RenderTarget target = gl_render_target(GL_RGBA32F, size, size, true);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    gl.Viewport(0, 0, size, size);
    gl.ClearColor(-1, -1, -1, -1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_CULL_FACE);
    render_scene_begin(view_projection, eye, materials, lighting);
    render_mesh(mesh, 0);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_DEPTH_TEST);
    std::vector<float> rgba(size_t(size) * size * 4), red(size_t(size) * size);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, rgba.data());
    for (size_t i = 0; i < red.size(); ++i) red[i] = rgba[i * 4];
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
    return red;
}

} // namespace

TEST(BrdfLut, MatchesCpuSplitSumIntegration)
{
    ASSERT_TRUE(pbr_context());
    unsigned lut = ibl_brdf_lut();
    std::vector<float> t = read_lut(lut);
    const int N = BRDF_LUT_SIZE, GRID = 32;
    double max_error = 0;
    for (int gy = 0; gy < GRID; ++gy)
        for (int gx = 0; gx < GRID; ++gx) {
            int x = gx * N / GRID + N / (2 * GRID), y = gy * N / GRID + N / (2 * GRID);
            double scale, bias;
            cpu_split_sum((x + 0.5) / N, (y + 0.5) / N, 256, scale, bias);
            const float* texel = &t[(size_t(y) * N + x) * 2];
            max_error = fmax(max_error, fmax(fabs(texel[0] - scale), fabs(texel[1] - bias)));
            EXPECT_NEAR(texel[0], scale, 0.01) << "n.v " << (x + 0.5) / N << " r " << (y + 0.5) / N;
            EXPECT_NEAR(texel[1], bias, 0.01) << "n.v " << (x + 0.5) / N << " r " << (y + 0.5) / N;
        }
    float max_sum = 0;
    for (int i = 0; i < N * N; ++i) max_sum = fmaxf(max_sum, t[i * 2] + t[i * 2 + 1]);
    EXPECT_LE(max_sum, 1 + 1e-3);
    // n.v = 1, roughness = 0: the corner texel (n.v 1 - 0.5/N, roughness 0.5/N).
    const float* corner = &t[size_t(N - 1) * 2];
    EXPECT_NEAR(corner[0], 1, 0.01);
    EXPECT_NEAR(corner[1], 0, 0.01);
    double scale, bias;
    cpu_split_sum(1, 1e-3, 64, scale, bias); // (roughness exactly 0 is a delta: D = 0 / 0)
    EXPECT_NEAR(scale, 1, 1e-6);
    EXPECT_NEAR(bias, 0, 1e-6);
    // The split sum's energy loss for a white metal (F0 = 1): 1 - (scale + bias).
    const float* grazing_rough = &t[(size_t(N - 1) * N + 0) * 2];
    const float* normal_rough = &t[(size_t(N - 1) * N + N - 1) * 2];
    const float* half_rough = &t[(size_t(N - 1) * N + N / 2) * 2];
    printf("[ LUT ] max |GPU - CPU| over 32x32 = %.4f, max scale + bias = %.4f\n", max_error,
           max_sum);
    printf("[ LUT ] white metal, roughness %.3f: loss %.3f at n.v %.3f, %.3f at n.v %.3f, %.3f at "
           "n.v %.3f\n",
           (N - 0.5) / N, 1 - grazing_rough[0] - grazing_rough[1], 0.5 / N,
           1 - half_rough[0] - half_rough[1], (N / 2 + 0.5) / N,
           1 - normal_rough[0] - normal_rough[1], (N - 0.5) / N);
    gl.DeleteTextures(1, &lut);
}

TEST(WhiteFurnace, NoEnergyCreatedAndNormalIncidenceRight)
{
    ASSERT_TRUE(pbr_context());
    const int ENV = 16;
    unsigned env = environment_cube(ENV, white);
    unsigned irradiance = ibl_irradiance(env, ENV), prefiltered = ibl_prefilter(env, ENV);
    unsigned lut = ibl_brdf_lut();
    const int ROUGH = 5;
    Materials materials = materials_create(4, 2 * ROUGH);
    for (int metal = 0; metal < 2; ++metal)
        for (int r = 0; r < ROUGH; ++r)
            materials_upload_constant(materials, metal * ROUGH + r, glm::vec3(1), float(metal),
                                      float(r) / (ROUGH - 1));
    materials_finish(materials);
    SceneLighting lighting = {0, 0, {irradiance, 0}, {prefiltered, 0}, lut, {1, 0}, 1e9f};
    const int SIZE = 96;
    glm::vec3 eye(0, 0, 4);
    glm::mat4 vp = glm::perspective(0.56f, 1.f, 0.1f, 10.f) *
                   glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    for (int metal = 0; metal < 2; ++metal)
        for (int r = 0; r < ROUGH; ++r) {
            Mesh mesh = {};
            mesh_add_sphere(mesh, glm::vec3(0), 1, 48, 96, (unsigned char)(metal * ROUGH + r));
            GpuMesh gpu = gpu_mesh_upload(mesh);
            mesh_free(mesh);
            std::vector<float> red = render_red(gpu, SIZE, vp, eye, materials, lighting);
            float max_value = 0, min_value = 2;
            int covered = 0;
            for (float v : red)
                if (v >= 0) {
                    ++covered;
                    max_value = fmaxf(max_value, v);
                    min_value = fminf(min_value, v);
                }
            float centre = red[size_t(SIZE / 2) * SIZE + SIZE / 2];
            printf("[ furnace ] %s roughness %.2f: normal incidence %.4f, max %.4f, min (grazing) "
                   "%.4f\n",
                   metal ? "metal     " : "dielectric", float(r) / (ROUGH - 1), centre, max_value,
                   min_value);
            EXPECT_GT(covered, SIZE * SIZE / 4);
            EXPECT_LE(max_value, 1 + 1e-2);
            if (!metal) {
                EXPECT_GE(centre, 0.9f);
                EXPECT_LE(centre, 1.0f);
            } else if (r == 0) {
                EXPECT_NEAR(centre, 1, 0.01);
            }
        }
    unsigned textures[] = {env, irradiance, prefiltered, lut, materials.albedo, materials.normal};
    gl.DeleteTextures(6, textures);
}

TEST(Irradiance, ConstantEnvironmentGivesLambertRadianceL)
{
    ASSERT_TRUE(pbr_context());
    // Convention: the irradiance map stores E / pi, so a white Lambert surface (albedo 1) under
    // the scene's diffuse term kd * irradiance * albedo reflects the stored value itself.
    const int ENV = 32;
    unsigned env = environment_cube(ENV, constant_l);
    unsigned irradiance = ibl_irradiance(env, ENV);
    std::vector<float> t = read_cube(irradiance, 0, IRRADIANCE_SIZE);
    glm::vec3 l = constant_l(glm::vec3(0));
    float worst = 0;
    for (size_t i = 0; i < t.size(); i += 4)
        for (int c = 0; c < 3; ++c) worst = fmaxf(worst, fabsf(t[i + c] / l[c] - 1));
    printf("[ irradiance ] constant L: worst relative error %.4f (eq. 3.1, N1 = %d, N2 = %d)\n",
           worst, IRRADIANCE_PHI_STEPS, IRRADIANCE_THETA_STEPS);
    EXPECT_LE(worst, 0.02f);

    // Through the scene program: a white dielectric (roughness 1) with the specular term's map
    // left unbound (it reads 0), so only kd * irradiance * albedo remains; at normal incidence
    // kd = 1 - F0 = 0.96: the diffuse term gives 0.96 L, i.e. the Lambert share of L.
    Materials materials = materials_create(4, 1);
    materials_upload_constant(materials, 0, glm::vec3(1), 0, 1);
    materials_finish(materials);
    Mesh mesh = {};
    mesh_add_sphere(mesh, glm::vec3(0), 1, 32, 64, 0);
    GpuMesh gpu = gpu_mesh_upload(mesh);
    mesh_free(mesh);
    unsigned lut = ibl_brdf_lut();
    SceneLighting lighting = {0, 0, {irradiance, 0}, {0, 0}, lut, {1, 0}, 1e9f};
    glm::vec3 eye(0, 0, 4);
    glm::mat4 vp = glm::perspective(0.56f, 1.f, 0.1f, 10.f) *
                   glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    std::vector<float> red = render_red(gpu, 32, vp, eye, materials, lighting);
    float diffuse = red[16 * 32 + 16];
    printf("[ irradiance ] scene program, diffuse term at normal incidence: %.4f = %.4f x 0.96 L\n",
           diffuse, diffuse / (0.96f * l.x));
    EXPECT_NEAR(diffuse / (0.96f * l.x), 1, 0.02);
    unsigned textures[] = {irradiance, env, lut, materials.albedo, materials.normal};
    gl.DeleteTextures(5, textures);

    // Sky of radiance 1 above the horizon: n = +y sees L, n = -y nothing, a horizontal n half.
    unsigned sky = environment_cube(128, upper_half);
    irradiance = ibl_irradiance(sky, 128);
    t = read_cube(irradiance, 0, IRRADIANCE_SIZE);
    int centre = (IRRADIANCE_SIZE / 2) * IRRADIANCE_SIZE + IRRADIANCE_SIZE / 2;
    int face = IRRADIANCE_SIZE * IRRADIANCE_SIZE;
    EXPECT_NEAR(t[(2 * face + centre) * 4], 1, 0.02);   // +y
    EXPECT_NEAR(t[(3 * face + centre) * 4], 0, 0.02);   // -y
    EXPECT_NEAR(t[(0 * face + centre) * 4], 0.5, 0.03); // +x
    EXPECT_NEAR(t[(4 * face + centre) * 4], 0.5, 0.03); // +z
    gl.DeleteTextures(1, &irradiance);
    gl.DeleteTextures(1, &sky);
}

TEST(Prefilter, MipZeroIsTheProbeAndMipsGetSmoother)
{
    ASSERT_TRUE(pbr_context());
    ASSERT_TRUE(intro::init(*SCENES[0], 0, 0));
    ASSERT_TRUE(pbr_context());
    const IblMaps& l = intro::lighting();
    std::vector<float> probe = read_cube(l.probe[0], 0, PROBE_SIZE);
    std::vector<float> mip0 = read_cube(l.prefiltered[0], 0, PREFILTER_SIZE);
    ASSERT_EQ(probe.size(), mip0.size());
    float worst = 0, peak = 0;
    for (size_t i = 0; i < probe.size(); ++i) {
        if ((i & 3) == 3) continue;
        // In units of the float16 step at the probe's value (<= |probe| / 1024), + 1e-4.
        worst = fmaxf(worst, fabsf(mip0[i] - probe[i]) / (fabsf(probe[i]) / 1024 + 1e-4f));
        peak = fmaxf(peak, probe[i]);
    }
    // Tolerance: 1.5 float16 steps (both are RGBA16F; the lookup at a texel centre may round).
    printf("[ prefilter ] mip 0 vs probe: worst |d| = %.2f float16 steps (probe peak %.2f)\n",
           worst, peak);
    EXPECT_LE(worst, 1.5f);
    EXPECT_GT(peak, 0.05f); // the probe is lit

    // Smoothness: each further mip has a lower luminance variance over the whole cube. (Per
    // face it need not: blurring spreads the ceiling lamps' light from +y into the upper rows of
    // the side faces, which raises those faces' variance; the test below checks per face on a
    // noise environment, where no such leak exists.)
    double previous[7], variance[7];
    for (int level = 0; level < PREFILTER_LEVELS; ++level) {
        cube_variances(l.prefiltered[0], level, PREFILTER_SIZE >> level, variance);
        printf("[ prefilter ] room probe, mip %d (roughness %.2f): variance over the cube %.3e, "
               "per face",
               level, float(level) / (PREFILTER_LEVELS - 1), variance[6]);
        for (int f = 0; f < 6; ++f) printf(" %.1e", variance[f]);
        printf("\n");
        if (level) EXPECT_LT(variance[6], previous[6]) << "mip " << level;
        memcpy(previous, variance, sizeof previous);
    }
}

TEST(Prefilter, EveryFaceGetsSmootherMipByMipOnNoise)
{
    ASSERT_TRUE(pbr_context());
    unsigned env = environment_cube(64, noise);
    unsigned prefiltered = ibl_prefilter(env, 64);
    double previous[7], variance[7];
    for (int level = 0; level < PREFILTER_LEVELS; ++level) {
        cube_variances(prefiltered, level, PREFILTER_SIZE >> level, variance);
        printf("[ prefilter ] noise, mip %d: variance per face", level);
        for (int f = 0; f < 6; ++f) {
            printf(" %.2e", variance[f]);
            if (level) EXPECT_LT(variance[f], previous[f]) << "face " << f << " mip " << level;
        }
        printf("\n");
        memcpy(previous, variance, sizeof previous);
    }
    gl.DeleteTextures(1, &prefiltered);
    gl.DeleteTextures(1, &env);
}

TEST(PointLight, InverseSquareFalloffOnLambert)
{
    ASSERT_TRUE(pbr_context());
    Materials materials = materials_create(4, 1);
    materials_upload_constant(materials, 0, glm::vec3(1), 0, 1);
    materials_finish(materials);
    Mesh mesh = {};
    mesh_add_quad(mesh, glm::vec3(-4, 0, 4), glm::vec3(8, 0, 0), glm::vec3(0, 0, -8), 1, 0);
    GpuMesh gpu = gpu_mesh_upload(mesh);
    mesh_free(mesh);
    const int SIZE = 16;
    float value[2];
    for (int i = 0; i < 2; ++i) {
        float d = i ? 2.f : 1.f;
        // Camera and light at height d above the surface: at the centre pixel l = v = n for
        // both distances, so only the 1/d^2 attenuation differs.
        glm::vec3 eye(0, d, 0);
        glm::vec4 light(0, d, 0, 3);
        glm::mat4 vp = glm::perspective(0.2f, 1.f, 0.05f, 10.f) *
                       glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 0, -1));
        SceneLighting lighting = {&light, 1, {0, 0}, {0, 0}, 0, {0, 0}, 1e9f};
        std::vector<float> red = render_red(gpu, SIZE, vp, eye, materials, lighting);
        value[i] = red[size_t(SIZE / 2) * SIZE + SIZE / 2];
    }
    printf("[ point light ] radiance at d = 1: %.5f, d = 2: %.5f, ratio %.4f\n", value[0], value[1],
           value[0] / value[1]);
    EXPECT_NEAR(value[0] / value[1], 4, 0.04);
    // Lambert part alone would be 0.96 / pi * I / d^2; the rough specular lobe adds to it.
    EXPECT_GT(value[0], 0.96f / 3.14159265f * 3);
    unsigned textures[] = {materials.albedo, materials.normal};
    gl.DeleteTextures(2, textures);
}
