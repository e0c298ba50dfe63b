// A Mesh on the GPU: one vertex buffer, one index buffer, one vertex array.
#pragma once
#include "content/mesh.h"

struct GpuMesh {
    unsigned vertex_array, vertex_buffer, index_buffer;
    int index_count;
};

// Vertex fields go to the attribute locations of shaders/layout.glsl (ATTR_*).
GpuMesh gpu_mesh_upload(const Mesh& mesh);
void gpu_mesh_draw(const GpuMesh& mesh);
