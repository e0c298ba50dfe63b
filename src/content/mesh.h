// CPU-side geometry: what the generators produce and the renderer uploads.
// No STL in the core (the exe has no C++ runtime): plain arrays that grow by doubling.
#pragma once
#include <glm/glm.hpp>

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 tangent; // along +u; the bitangent is rebuilt in the shader by a cross product
    glm::vec2 uv;
    glm::vec3 weights;       // skinning weights, sum to one
    unsigned char joints[3]; // skinning joint ids (with `material`: one uvec4 attribute)
    unsigned char material;  // index into the material table (render/materials)
};

struct Mesh {
    Vertex* vertices;
    unsigned* indices;
    int vertex_count, vertex_capacity;
    int index_count, index_capacity;
};

// Appends a vertex / a triangle; returns the new vertex's index.
int mesh_add_vertex(Mesh& mesh, const Vertex& v);
void mesh_add_triangle(Mesh& mesh, unsigned a, unsigned b, unsigned c);
void mesh_free(Mesh& mesh);

// A parallelogram p0, p0+du, p0+dv, p0+du+dv facing du x dv. The tangent follows du; texture
// coordinates are the world position projected on (tangent, bitangent), `uv_scale` world
// units per repeat, so that neighbouring quads of one wall continue the same pattern.
void mesh_add_quad(Mesh& mesh, glm::vec3 p0, glm::vec3 du, glm::vec3 dv, float uv_scale,
                   unsigned char material);

// An axis-aligned box from `lo` to `hi`, faces pointing out (or in, for a room's shell).
void mesh_add_box(Mesh& mesh, glm::vec3 lo, glm::vec3 hi, bool inward, float uv_scale,
                  unsigned char material);
