#include "render/renderer.h"
#include "animation/rig.h"
#include "config.h"
#include "gl/gl_util.h"
#include "shaders.h"
#include <glm/gtc/type_ptr.hpp>
#include <math.h>

namespace {

struct Programs {
    unsigned scene, sky, post, empty_vertex_array;
};
Programs programs;

unsigned char srgb_byte(float linear)
{
    float x = linear <= 0.0031308f ? 12.92f * linear : 1.055f * exp2f(log2f(linear) / 2.4f) - 0.055f;
    return (unsigned char)(x <= 0 ? 0 : x >= 1 ? 255 : x * 255 + 0.5f);
}

unsigned char unit_byte(float x) { return (unsigned char)(x <= 0 ? 0 : x >= 1 ? 255 : x * 255 + 0.5f); }

}  // namespace

Materials materials_create(int size, int layers)
{
    Materials m;
    m.size = size;
    m.layers = layers;
    m.albedo = gl_texture_array(GL_SRGB8_ALPHA8, size, layers);
    m.surface = gl_texture_array(GL_RGBA8, size, layers);
    m.normal = gl_texture_array(GL_RGBA8, size, layers);
    return m;
}

void materials_upload(const Materials& m, int layer, const unsigned char* albedo,
                      const unsigned char* surface, const unsigned char* normal)
{
    const unsigned textures[3] = {m.albedo, m.surface, m.normal};
    const unsigned char* data[3] = {albedo, surface, normal};
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int i = 0; i < 3; ++i)
        gl.TextureSubImage3D(textures[i], 0, 0, 0, layer, m.size, m.size, 1, GL_RGBA,
                             GL_UNSIGNED_BYTE, data[i]);
}

void materials_finish(const Materials& m)
{
    gl.GenerateTextureMipmap(m.albedo);
    gl.GenerateTextureMipmap(m.surface);
    gl.GenerateTextureMipmap(m.normal);
}

void materials_upload_constant(const Materials& m, int layer, glm::vec3 albedo, float metalness,
                               float roughness)
{
    int texels = m.size * m.size;
    unsigned char* maps = new unsigned char[texels * 12];
    for (int i = 0; i < texels; ++i) {
        unsigned char* a = maps + i * 4;
        unsigned char* s = a + texels * 4;
        unsigned char* n = s + texels * 4;
        a[0] = srgb_byte(albedo.x), a[1] = srgb_byte(albedo.y), a[2] = srgb_byte(albedo.z);
        s[0] = unit_byte(metalness), s[1] = unit_byte(roughness), s[2] = 0;
        n[0] = n[1] = 128, n[2] = 255;
        a[3] = s[3] = n[3] = 255;
    }
    materials_upload(m, layer, maps, maps + texels * 4, maps + texels * 8);
    delete[] maps;
}

bool renderer_init()
{
    programs.scene = gl_program(shader_scene_vert, shader_scene_frag);
    programs.post = gl_program(shader_post_vert, shader_post_frag);
    gl.CreateVertexArrays(1, &programs.empty_vertex_array);
#if EXTRA_SCENES // the sky is the material scene's background only
    programs.sky = gl_program(shader_post_vert, shader_sky_frag);
    if (!programs.sky) return false;
#endif
    return programs.scene && programs.post;
}

void render_scene_begin(const glm::mat4& view_projection, glm::vec3 eye, const Materials& materials,
                        const SceneLighting& lighting)
{
    gl.Enable(GL_DEPTH_TEST);
    gl.UseProgram(programs.scene);
    gl.UniformMatrix4fv(0, 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.Uniform3fv(2, 1, glm::value_ptr(eye));
    gl.Uniform1i(3, lighting.light_count);
    gl.Uniform2f(4, lighting.ibl[0], lighting.ibl[1]);
    gl.Uniform1f(5, float(PREFILTER_LEVELS - 1));
    gl.Uniform1f(6, lighting.probe_split);
    if (lighting.light_count)
        gl.Uniform4fv(40, lighting.light_count, glm::value_ptr(lighting.lights[0]));
    const unsigned textures[8] = {materials.albedo,          materials.surface,
                                  materials.normal,          lighting.irradiance[0],
                                  lighting.prefiltered[0],   lighting.brdf_lut,
                                  lighting.irradiance[1],    lighting.prefiltered[1]};
    for (int i = 0; i < 8; ++i) gl.BindTextureUnit(i, textures[i]);
}

void render_mesh(const GpuMesh& mesh, const glm::mat4* joints)
{
    gl.Uniform1i(1, joints != 0);
    if (joints) gl.UniformMatrix4fv(8, JOINT_COUNT, GL_FALSE, glm::value_ptr(joints[0]));
    gpu_mesh_draw(mesh);
}

#if EXTRA_SCENES
void render_sky(unsigned cube, const glm::mat4& view_projection)
{
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(programs.sky);
    gl.BindTextureUnit(0, cube);
    gl.UniformMatrix4fv(1, 1, GL_FALSE, glm::value_ptr(glm::inverse(view_projection)));
    gl.BindVertexArray(programs.empty_vertex_array);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}
#endif

void render_post(unsigned hdr, float exposure)
{
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(programs.post);
    gl.BindTextureUnit(0, hdr);
    gl.Uniform1f(0, exposure);
    gl.BindVertexArray(programs.empty_vertex_array);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void mesh_add_sphere(Mesh& mesh, glm::vec3 center, float radius, int rings, int segments,
                     unsigned char material)
{
    int first = mesh.vertex_count;
    for (int i = 0; i <= rings; ++i) {
        float theta = 3.14159265f * i / rings; // from the north pole
        for (int j = 0; j <= segments; ++j) {
            float phi = 6.2831853f * j / segments;
            Vertex v = {};
            v.normal = glm::vec3(sinf(theta) * cosf(phi), cosf(theta), -sinf(theta) * sinf(phi));
            v.position = center + radius * v.normal;
            v.tangent = glm::vec3(-sinf(phi), 0, -cosf(phi)); // d position / d phi
            v.uv = glm::vec2(float(j) / segments, 1 - float(i) / rings);
            v.weights = glm::vec3(1, 0, 0);
            v.material = material;
            mesh_add_vertex(mesh, v);
        }
    }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            unsigned a = first + i * (segments + 1) + j, b = a + segments + 1;
            mesh_add_triangle(mesh, a, b, a + 1);
            mesh_add_triangle(mesh, a + 1, b, b + 1);
        }
}
