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
    m.lamp_layer = -1;
    STAT(intro_stats.textures += layers);
    m.albedo = gl_texture_array(GL_SRGB8_ALPHA8, size, layers); // (alpha stays linear)
    m.normal = gl_texture_array(GL_RGBA8, size, layers);
    return m;
}

void materials_upload(const Materials& m, int layer, const unsigned char* albedo,
                      const unsigned char* normal)
{
    const unsigned textures[2] = {m.albedo, m.normal};
    const unsigned char* data[2] = {albedo, normal};
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int i = 0; i < 2; ++i)
        gl.TextureSubImage3D(textures[i], 0, 0, 0, layer, m.size, m.size, 1, GL_RGBA,
                             GL_UNSIGNED_BYTE, data[i]);
}

void materials_finish(const Materials& m)
{
    gl.GenerateTextureMipmap(m.albedo);
    gl.GenerateTextureMipmap(m.normal);
}

void materials_upload_constant(const Materials& m, int layer, glm::vec3 albedo, float metalness,
                               float roughness)
{
    int texels = m.size * m.size;
    unsigned char* maps = new unsigned char[texels * 8];
    for (int i = 0; i < texels; ++i) {
        unsigned char* a = maps + i * 4;
        unsigned char* n = a + texels * 4;
        a[0] = srgb_byte(albedo.x), a[1] = srgb_byte(albedo.y), a[2] = srgb_byte(albedo.z);
        a[3] = unit_byte(metalness);
        n[0] = n[1] = 128, n[2] = 255, n[3] = unit_byte(roughness);
    }
    materials_upload(m, layer, maps, maps + texels * 4);
    delete[] maps;
}
