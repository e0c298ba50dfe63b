// A Mesh on the GPU: one vertex buffer, one index buffer, one vertex array.
#pragma once
#include "config.h"
#include "content/mesh.h"

// The triangles go up sorted into slices along z, each with the box its vertices span: the
// scene pass lights each slice with the lights that reach it (World::light_range), so
// that the corridor's far lamps cost nothing where they add nothing (shaders run every branch
// on llvmpipe: only the loop's count saves work).
const int MESH_SLICES_MAX = 32;
struct MeshSlice {
    int first, count; // indices
    glm::vec3 lo, hi;
};

struct GpuMesh {
    unsigned vertex_array, vertex_buffer, index_buffer;
    int index_count;
    int slice_count;
    MeshSlice slices[MESH_SLICES_MAX];
};

// Vertex fields go to the attribute locations of shaders/layout.glsl (ATTR_*).
GpuMesh gpu_mesh_upload(const Mesh& mesh);
void gpu_mesh_draw(const GpuMesh& mesh);
// Draws slice `slice` only.
void gpu_mesh_draw_slice(const GpuMesh& mesh, int slice);
