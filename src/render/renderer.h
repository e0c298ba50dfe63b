// Scene rendering: material layer arrays, the PBR scene program, background and post.
#pragma once
#include "render/gpu_mesh.h"
#include <glm/glm.hpp>

// Three 2D array textures, one layer per material (Vertex.material): albedo (sRGB), surface
// (r metalness, g roughness, b height) and tangent-space normal, RGBA8, full mip chains.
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

// What the scene program lights with.
struct SceneLighting {
    const glm::vec4* lights; // xyz = position, w = intensity (radiant intensity, W/sr-like)
    int light_count;         // <= 16
    // Probe 0 (room) and 1 (corridor): 0 where the scale is 0.
    unsigned irradiance[2], prefiltered[2], brdf_lut;
    float ibl[2];            // scale of each probe's image based term (0: point lights only)
    float probe_split;       // z where probe 1 takes over (1 m blend); huge: probe 0 only
};

// Compiles the programs; false if one failed.
bool renderer_init();
// Binds the scene program, camera, lights and textures for the render_mesh calls that follow,
// with depth test on, into the bound framebuffer.
void render_scene_begin(const glm::mat4& view_projection, glm::vec3 eye, const Materials& materials,
                        const SceneLighting& lighting);
// `joints` (JOINT_COUNT skinning matrices) for a skinned mesh, null for a static one.
void render_mesh(const GpuMesh& mesh, const glm::mat4* joints);
// Draws `cube` as the background seen through view_projection (no depth written).
void render_sky(unsigned cube, const glm::mat4& view_projection);
// Tone maps `hdr` into the bound framebuffer's current viewport (see shaders/post.frag).
void render_post(unsigned hdr, float exposure);

// A UV sphere (rings x segments quads), tangent along +u (east), static skinning.
void mesh_add_sphere(Mesh& mesh, glm::vec3 center, float radius, int rings, int segments,
                     unsigned char material);
