// Geometry generators shared by the robot and the room: the sweep generator (thesis 3.3),
// bevelled blocks, normals and tangents (eq. 2.15), and the seeded PRNG.
#include "content/content.h"
#include <math.h>
#include <string.h>

void rng_seed(Rng& rng, unsigned seed)
{
    rng.state = hash_u32(seed) | 1; // xorshift must never hold 0
}

unsigned rng_next(Rng& rng)
{
    unsigned x = rng.state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return rng.state = x;
}

float rng_float(Rng& rng) { return (rng_next(rng) >> 8) * (1.0f / 16777216.0f); }

unsigned hash_u32(unsigned x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

glm::vec3 triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 uv0, glm::vec2 uv1,
                           glm::vec2 uv2)
{
    glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    glm::vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
    float det = d1.x * d2.y - d2.x * d1.y;
    if (fabsf(det) < 1e-12f) return glm::vec3(0); // degenerate mapping: contributes nothing
    return (d2.y * e1 - d1.y * e2) / det;
}

void mesh_accumulate_normals(Mesh& mesh, int first_vertex, int first_index)
{
    for (int v = first_vertex; v < mesh.vertex_count; ++v)
        mesh.vertices[v].normal = mesh.vertices[v].tangent = glm::vec3(0);
    for (int i = first_index; i + 2 < mesh.index_count; i += 3) {
        Vertex* t[3];
        for (int k = 0; k < 3; ++k) t[k] = &mesh.vertices[mesh.indices[i + k]];
        // Unnormalised cross product: larger triangles weigh more, degenerate ones nothing.
        glm::vec3 n = glm::cross(t[1]->position - t[0]->position, t[2]->position - t[0]->position);
        glm::vec3 tan = triangle_tangent(t[0]->position, t[1]->position, t[2]->position, t[0]->uv,
                                         t[1]->uv, t[2]->uv);
        float len = glm::length(tan);
        if (len > 0) tan *= glm::length(n) / len; // weigh tangents like normals
        for (int k = 0; k < 3; ++k) {
            t[k]->normal += n;
            t[k]->tangent += tan;
        }
    }
}

void mesh_finish_normals(Mesh& mesh, int first_vertex)
{
    for (int v = first_vertex; v < mesh.vertex_count; ++v) {
        Vertex& x = mesh.vertices[v];
        float len = glm::length(x.normal);
        x.normal = len > 0 ? x.normal / len : glm::vec3(0, 1, 0);
        glm::vec3 t = x.tangent - x.normal * glm::dot(x.normal, x.tangent);
        len = glm::length(t);
        if (len < 1e-8f) { // no usable mapping: any unit vector orthogonal to the normal
            t = glm::cross(fabsf(x.normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0),
                           x.normal);
            len = glm::length(t);
        }
        x.tangent = t / len;
    }
}

void mesh_transform(Mesh& mesh, int first_vertex, const glm::mat3& rotation, glm::vec3 offset)
{
    for (int v = first_vertex; v < mesh.vertex_count; ++v) {
        Vertex& x = mesh.vertices[v];
        x.position = rotation * x.position + offset;
        x.normal = rotation * x.normal;
        x.tangent = rotation * x.tangent;
    }
}

float sweep_angle(int point, int points, float chamfer)
{
    // The half-step phase centres wide face (0, 1) on +z.
    float shift = (point & 1) ? chamfer : -chamfer;
    return (point - 0.5f + shift) * (6.28318531f / points);
}

int sweep_generate(Mesh& mesh, const SweepDesc& d)
{
    int first_vertex = mesh.vertex_count, first_index = mesh.index_count;
    // Phase 1: the points. Texture v follows the profile's length so texels keep their shape.
    float length = 0;
    for (int r = 1; r < d.rings; ++r)
        length +=
            glm::length(glm::vec2(d.heights[r] - d.heights[r - 1], d.radii[r] - d.radii[r - 1]));
    float along = 0;
    int per_ring = d.smooth ? d.points + 1 : 2 * d.points;
    for (int r = 0; r < d.rings; ++r) {
        if (r)
            along += glm::length(
                glm::vec2(d.heights[r] - d.heights[r - 1], d.radii[r] - d.radii[r - 1]));
        float v = length > 0 ? along / length : 0;
        for (int k = 0; k < per_ring; ++k) {
            // Faceted: vertex k is the start (even k) or end (odd k) of face k / 2.
            int point = d.smooth ? k : (k >> 1) + (k & 1);
            float a = sweep_angle(point, d.points, d.chamfer);
            Vertex x;
            memset(&x, 0, sizeof x);
            x.position = d.origin + glm::vec3(d.radii[r] * d.squash_x * sinf(a), d.heights[r],
                                              d.radii[r] * d.squash_z * cosf(a));
            float u;
            if (d.smooth)
                u = (float)k / d.points;
            else {
                int face = k >> 1;
                float u0 = (face & 1) ? ROBOT_STRIPE_U : 0, u1 = (face & 1) ? 1 : ROBOT_STRIPE_U;
                u = (k & 1) ? u1 : u0;
            }
            x.uv = glm::vec2(u, v);
            x.weights.x = 1;
            x.material = d.material;
            mesh_add_vertex(mesh, x);
        }
    }
    // Phase 2: the triangles, counter-clockwise seen from outside (u right, v up).
    for (int r = 0; r + 1 < d.rings; ++r)
        for (int f = 0; f < d.points; ++f) {
            unsigned a0 = first_vertex + r * per_ring + (d.smooth ? f : 2 * f);
            unsigned b0 = a0 + 1, a1 = a0 + per_ring, b1 = b0 + per_ring;
            mesh_add_triangle(mesh, a0, b0, b1);
            mesh_add_triangle(mesh, a0, b1, a1);
        }
    mesh_accumulate_normals(mesh, first_vertex, first_index);
    if (d.smooth) // the seam's two columns are one point: share their sums
        for (int r = 0; r < d.rings; ++r) {
            Vertex& s = mesh.vertices[first_vertex + r * per_ring];
            Vertex& e = mesh.vertices[first_vertex + r * per_ring + d.points];
            s.normal = e.normal = s.normal + e.normal;
            s.tangent = e.tangent = s.tangent + e.tangent;
        }
    mesh_finish_normals(mesh, first_vertex);
    return first_vertex;
}

// A flat convex polygon, fanned; turned to face away from `inside`. UVs: the points projected
// on an in-plane basis, fitted to [u0, u1] x [0, 1].
static void add_polygon(Mesh& mesh, const glm::vec3* p, int count, glm::vec3 inside, float u0,
                        float u1, unsigned char material)
{
    glm::vec3 n(0), centroid(0);
    for (int i = 0; i < count; ++i) {
        n += glm::cross(p[i], p[(i + 1) % count]); // Newell
        centroid += p[i];
    }
    float area2 = glm::length(n);
    if (area2 < 1e-9f) return;
    n /= area2;
    centroid /= (float)count;
    bool flip = glm::dot(n, centroid - inside) < 0;
    if (flip) n = -n;
    glm::vec3 t = glm::cross(fabsf(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1), n);
    t = glm::normalize(t);
    glm::vec3 b = glm::cross(n, t);
    float lo_u = 1e30f, hi_u = -1e30f, lo_v = 1e30f, hi_v = -1e30f;
    for (int i = 0; i < count; ++i) {
        float pu = glm::dot(p[i], t), pv = glm::dot(p[i], b);
        lo_u = glm::min(lo_u, pu), hi_u = glm::max(hi_u, pu);
        lo_v = glm::min(lo_v, pv), hi_v = glm::max(hi_v, pv);
    }
    if (u1 <= u0) { // world-projected UVs, (u0 - u1) metres per repeat
        lo_u = lo_v = 0;
        hi_u = hi_v = u0 - u1;
        u0 = 0, u1 = 1;
    }
    unsigned base = mesh.vertex_count;
    for (int i = 0; i < count; ++i) {
        Vertex x;
        memset(&x, 0, sizeof x);
        x.position = p[i];
        x.normal = n;
        x.tangent = t;
        float fu = (glm::dot(p[i], t) - lo_u) / glm::max(hi_u - lo_u, 1e-6f);
        float fv = (glm::dot(p[i], b) - lo_v) / glm::max(hi_v - lo_v, 1e-6f);
        x.uv = glm::vec2(u0 + (u1 - u0) * fu, fv);
        x.weights.x = 1;
        x.material = material;
        mesh_add_vertex(mesh, x);
    }
    for (int i = 1; i + 1 < count; ++i)
        if (flip)
            mesh_add_triangle(mesh, base, base + i + 1, base + i);
        else
            mesh_add_triangle(mesh, base, base + i, base + i + 1);
}

void content_add_block(Mesh& mesh, glm::vec3 center, glm::vec3 half, float top_x, float top_z,
                       float bevel, float main_u, unsigned char material)
{
    // Corner c (bits: x, y, z sign) seen from face axis a: the corner pulled in by the bevel
    // along the two other axes. The 6 faces, 12 edge strips and 8 corner triangles use them.
    glm::vec3 pt[8][3];
    for (int c = 0; c < 8; ++c)
        for (int a = 0; a < 3; ++a) {
            glm::vec3 s((c & 1) ? 1.f : -1.f, (c & 2) ? 1.f : -1.f, (c & 4) ? 1.f : -1.f);
            glm::vec3 h = half;
            if (c & 2) h.x *= top_x, h.z *= top_z;
            for (int k = 0; k < 3; ++k)
                if (k != a) h[k] -= bevel;
            pt[c][a] = center + s * h;
        }
    glm::vec3 q[4];
    float bu0 = main_u < 0 ? 0 : main_u, bu1 = main_u < 0 ? main_u : 1;
    for (int a = 0; a < 3; ++a) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int s = 0; s < 2; ++s) { // face a, side s: corners cycling over (b, c)
            static const unsigned char cyc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int i = 0; i < 4; ++i)
                q[i] = pt[(s << a) | (cyc[i][0] << b) | (cyc[i][1] << c)][a];
            add_polygon(mesh, q, 4, center, 0, main_u, material);
        }
        for (int e = 0; e < 4; ++e) { // edge strips along axis a, between faces b and c
            int corner = ((e & 1) << b) | ((e >> 1) << c);
            q[0] = pt[corner][b];
            q[1] = pt[corner | (1 << a)][b];
            q[2] = pt[corner | (1 << a)][c];
            q[3] = pt[corner][c];
            add_polygon(mesh, q, 4, center, bu0, bu1, material);
        }
    }
    for (int c = 0; c < 8; ++c) add_polygon(mesh, pt[c], 3, center, bu0, bu1, material);
}

void mesh_add_sphere(Mesh& mesh, glm::vec3 center, float radius, int rings, int segments,
                     unsigned char material)
{
    int first = mesh.vertex_count;
    for (int i = 0; i <= rings; ++i) {
        float theta = 3.14159265f * i / rings; // from the north pole
        for (int j = 0; j <= segments; ++j) {
            float phi = 6.2831853f * j / segments;
            Vertex v = {};
            v.normal = glm::vec3(sinf(theta) * cosf(phi), cosf(theta), -sinf(theta) * sinf(phi));
            v.position = center + radius * v.normal;
            v.tangent = glm::vec3(-sinf(phi), 0, -cosf(phi)); // d position / d phi
            v.uv = glm::vec2(float(j) / segments, 1 - float(i) / rings);
            v.weights = glm::vec3(1, 0, 0);
            v.material = material;
            mesh_add_vertex(mesh, v);
        }
    }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            unsigned a = first + i * (segments + 1) + j, b = a + segments + 1;
            mesh_add_triangle(mesh, a, b, a + 1);
            mesh_add_triangle(mesh, a + 1, b, b + 1);
        }
}
