// Material layers on the GPU: three 2D array textures, one layer per material
// (Vertex.material): albedo (sRGB), surface (r metalness, g roughness, b height) and
// tangent-space normal, RGBA8, full mip chains.
#pragma once
#include <glm/glm.hpp>

struct Materials {
    unsigned albedo, surface, normal;
    int size, layers;
};
Materials materials_create(int size, int layers);
// Uploads one layer (size^2 RGBA8 texels per map, row 0 = v of texel centre 0.5 / size).
void materials_upload(const Materials& materials, int layer, const unsigned char* albedo,
                      const unsigned char* surface, const unsigned char* normal);
// Generates the mip chains once every layer is in.
void materials_finish(const Materials& materials);
// A layer of one constant material (flat normal): for the sphere grid and the tests.
// `albedo` is linear; it is stored sRGB-encoded as the content's maps are.
void materials_upload_constant(const Materials& materials, int layer, glm::vec3 albedo,
                               float metalness, float roughness);
