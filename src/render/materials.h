// Material layers on the GPU: two 2D array textures, one layer per material (Vertex.material):
// albedo (sRGB) with the metalness in alpha, and the tangent-space normal with the roughness in
// alpha, RGBA8, full mip chains. (Two maps, not three: llvmpipe's time goes on texel reads, and
// the content's surface map carried only these two values the shading reads.)
#pragma once
#include <glm/glm.hpp>

struct Materials {
    unsigned albedo, normal;
    int size, layers;
    // The layer of the lamps' diffuser, or -1 (materials_create's default): a vertex material of
    // lamp_layer + i samples that layer and glows with light i (shaders/scene.frag).
    int lamp_layer;
};
Materials materials_create(int size, int layers);
// Uploads one layer (size^2 RGBA8 texels per map, row 0 = v of texel centre 0.5 / size), as
// content_generate_texture packs them.
void materials_upload(const Materials& materials, int layer, const unsigned char* albedo,
                      const unsigned char* normal);
// Generates the mip chains once every layer is in.
void materials_finish(const Materials& materials);
// A layer of one constant material (flat normal): for the sphere grid and the tests.
// `albedo` is linear; it is stored sRGB-encoded as the content's maps are.
void materials_upload_constant(const Materials& materials, int layer, glm::vec3 albedo,
                               float metalness, float roughness);
