#include "render/materials.h"
#include "core/stats.h"
#include "gl/gl_util.h"
#include <math.h>

namespace {

unsigned char srgb_byte(float linear)
{
    float x =
        linear <= 0.0031308f ? 12.92f * linear : 1.055f * exp2f(log2f(linear) / 2.4f) - 0.055f;
    return (unsigned char)(x <= 0 ? 0 : x >= 1 ? 255 : x * 255 + 0.5f);
}

unsigned char unit_byte(float x)
{
    return (unsigned char)(x <= 0 ? 0 : x >= 1 ? 255 : x * 255 + 0.5f);
}

} // namespace

Materials materials_create(int size, int layers)
{
    Materials m;
    m.size = size;
    m.layers = layers;
    STAT(intro_stats.textures += layers);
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
