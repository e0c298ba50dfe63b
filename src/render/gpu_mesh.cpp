#include "render/gpu_mesh.h"
#include "core/stats.h"
#include "gl/gl_api.h"
#include "layout.glsl"
#include <stddef.h>

// Sorts the triangles into slices along z by their first vertex (a counting sort), each slice's
// box from all its vertices.
static void slice(const Mesh& mesh, GpuMesh& gpu, unsigned* sorted)
{
    float z0 = 1e30f, z1 = -1e30f;
    for (int i = 0; i < mesh.vertex_count; ++i) {
        float z = mesh.vertices[i].position.z;
        z0 = z < z0 ? z : z0, z1 = z > z1 ? z : z1;
    }
    float length = (z1 - z0) / MESH_SLICES_MAX;
    length = length > MESH_SLICE ? length : MESH_SLICE;
    int n = int((z1 - z0) / length) + 1, triangles = mesh.index_count / 3;
    gpu.slice_count = n > MESH_SLICES_MAX ? MESH_SLICES_MAX : n;
    int at[MESH_SLICES_MAX + 1] = {};
    unsigned char* of = new unsigned char[triangles];
    for (int t = 0; t < triangles; ++t) {
        int k = int((mesh.vertices[mesh.indices[t * 3]].position.z - z0) / length);
        of[t] = (unsigned char)(k < gpu.slice_count ? k : gpu.slice_count - 1);
        ++at[of[t] + 1];
    }
    for (int k = 0; k < gpu.slice_count; ++k) {
        at[k + 1] += at[k];
        gpu.slices[k] = {at[k] * 3, (at[k + 1] - at[k]) * 3, glm::vec3(1e30f), glm::vec3(-1e30f)};
    }
    for (int t = 0; t < triangles; ++t) {
        MeshSlice& s = gpu.slices[of[t]];
        unsigned* to = sorted + at[of[t]]++ * 3;
        for (int v = 0; v < 3; ++v) {
            to[v] = mesh.indices[t * 3 + v];
            glm::vec3 p = mesh.vertices[to[v]].position;
            s.lo = glm::min(s.lo, p), s.hi = glm::max(s.hi, p);
        }
    }
    delete[] of;
}

GpuMesh gpu_mesh_upload(const Mesh& mesh)
{
    GpuMesh gpu;
    gpu.index_count = mesh.index_count;
    STAT(intro_stats.meshes++);
    STAT(intro_stats.triangles += mesh.index_count / 3);
    gl.CreateBuffers(1, &gpu.vertex_buffer);
    gl.NamedBufferStorage(gpu.vertex_buffer, sizeof(Vertex) * mesh.vertex_count, mesh.vertices, 0);
    unsigned* sorted = new unsigned[mesh.index_count];
    slice(mesh, gpu, sorted);
    gl.CreateBuffers(1, &gpu.index_buffer);
    gl.NamedBufferStorage(gpu.index_buffer, sizeof(unsigned) * mesh.index_count, sorted, 0);
    delete[] sorted;
    gl.CreateVertexArrays(1, &gpu.vertex_array);
    unsigned va = gpu.vertex_array;
    gl.VertexArrayVertexBuffer(va, 0, gpu.vertex_buffer, 0, sizeof(Vertex));
    gl.VertexArrayElementBuffer(va, gpu.index_buffer);
    // attributes[i] feeds location i: the table is in shaders/layout.glsl's ATTR_* order.
    static_assert(ATTR_POSITION == 0 && ATTR_NORMAL == 1 && ATTR_TANGENT == 2 && ATTR_UV == 3 &&
                      ATTR_WEIGHTS == 4 && ATTR_JOINTS == 5 && ATTR_COUNT == 6,
                  "attributes[] below lists the Vertex fields in location order");
    // The three joint ids and the material byte are one 4 x 8-bit fetch: AMD and Intel have no
    // 3 x 8-bit vertex format (the driver would emulate it), and 1-byte attributes at
    // unaligned offsets are slow paths too (tests/unit/test_vertex_format.cpp checks this).
    static_assert(offsetof(Vertex, material) == offsetof(Vertex, joints) + 3 &&
                      offsetof(Vertex, joints) % 4 == 0,
                  "joints[3] and material are one aligned 4-byte attribute");
    struct Attribute {
        unsigned char size, type_is_byte, offset;
    };
    static const Attribute attributes[] = {
        {3, 0, offsetof(Vertex, position)}, {3, 0, offsetof(Vertex, normal)},
        {3, 0, offsetof(Vertex, tangent)},  {2, 0, offsetof(Vertex, uv)},
        {3, 0, offsetof(Vertex, weights)},  {4, 1, offsetof(Vertex, joints)},
    };
    for (unsigned i = 0; i < sizeof attributes / sizeof *attributes; ++i) {
        gl.EnableVertexArrayAttrib(va, i);
        if (attributes[i].type_is_byte)
            gl.VertexArrayAttribIFormat(va, i, attributes[i].size, GL_UNSIGNED_BYTE,
                                        attributes[i].offset);
        else
            gl.VertexArrayAttribFormat(va, i, attributes[i].size, GL_FLOAT, GL_FALSE,
                                       attributes[i].offset);
        gl.VertexArrayAttribBinding(va, i, 0);
    }
    return gpu;
}

void gpu_mesh_draw(const GpuMesh& mesh)
{
    gl.BindVertexArray(mesh.vertex_array);
    gl.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, 0);
}

void gpu_mesh_draw_slice(const GpuMesh& mesh, int slice)
{
    gl.BindVertexArray(mesh.vertex_array);
    gl.DrawElements(GL_TRIANGLES, mesh.slices[slice].count, GL_UNSIGNED_INT,
                    (void*)(mesh.slices[slice].first * sizeof(unsigned)));
}
