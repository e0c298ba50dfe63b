#include "content/mesh.h"
#include <string.h>

template <class T> static void grow(T*& data, int count, int& capacity)
{
    if (count < capacity) return;
    int new_capacity = capacity ? capacity * 2 : 256;
    T* bigger = new T[new_capacity];
    if (data) {
        memcpy(bigger, data, sizeof(T) * count);
        delete[] data;
    }
    data = bigger;
    capacity = new_capacity;
}

int mesh_add_vertex(Mesh& mesh, const Vertex& v)
{
    grow(mesh.vertices, mesh.vertex_count, mesh.vertex_capacity);
    mesh.vertices[mesh.vertex_count] = v;
    return mesh.vertex_count++;
}

void mesh_add_triangle(Mesh& mesh, unsigned a, unsigned b, unsigned c)
{
    grow(mesh.indices, mesh.index_count + 2, mesh.index_capacity);
    mesh.indices[mesh.index_count++] = a;
    mesh.indices[mesh.index_count++] = b;
    mesh.indices[mesh.index_count++] = c;
}

void mesh_free(Mesh& mesh)
{
    delete[] mesh.vertices;
    delete[] mesh.indices;
    memset(&mesh, 0, sizeof mesh);
}

void mesh_add_quad(Mesh& mesh, glm::vec3 p0, glm::vec3 du, glm::vec3 dv, float uv_scale,
                   unsigned char material)
{
    glm::vec3 n = glm::normalize(glm::cross(du, dv));
    glm::vec3 t = glm::normalize(du);
    glm::vec3 b = glm::cross(n, t);
    unsigned base = mesh.vertex_count;
    for (int corner = 0; corner < 4; ++corner) {
        Vertex v;
        memset(&v, 0, sizeof v);
        v.position = p0 + ((corner & 1) ? du : glm::vec3(0)) + ((corner & 2) ? dv : glm::vec3(0));
        v.normal = n;
        v.tangent = t;
        v.uv = glm::vec2(glm::dot(v.position, t), glm::dot(v.position, b)) / uv_scale;
        v.weights.x = 1;
        v.material = material;
        mesh_add_vertex(mesh, v);
    }
    mesh_add_triangle(mesh, base, base + 1, base + 3);
    mesh_add_triangle(mesh, base, base + 3, base + 2);
}

void mesh_add_box(Mesh& mesh, glm::vec3 lo, glm::vec3 hi, bool inward, float uv_scale,
                  unsigned char material)
{
    glm::vec3 s = hi - lo, x(s.x, 0, 0), y(0, s.y, 0), z(0, 0, s.z);
    // (origin, du, dv) with du x dv pointing out of the box; swapping du and dv turns it in.
    const glm::vec3 faces[6][3] = {
        {lo, z, y}, {lo + x, y, z}, {lo, x, z}, {lo + y, z, x}, {lo, y, x}, {lo + z, x, y},
    };
    for (int f = 0; f < 6; ++f)
        mesh_add_quad(mesh, faces[f][0], inward ? faces[f][2] : faces[f][1],
                      inward ? faces[f][1] : faces[f][2], uv_scale, material);
}
