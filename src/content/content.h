// Procedural content, CPU side: material textures, the sweep generator, hand-made bodies, the
// robot (skinned, built from an L-system) and the room with its corridor. Everything here is
// deterministic: a seeded integer PRNG, no time or address dependence.
#pragma once
#include "config.h"
#include "content/mesh.h"
#include "layout.glsl"
#include <glm/glm.hpp>

// One layer of the material texture array each; a vertex's `material` byte is this index.
enum MaterialId {
    MAT_TREAD_PLATE,  // floor and ceiling: diamond tread plate, metallic
    MAT_BRICK,        // walls
    MAT_ROBOT_PAINT,  // robot: painted metal (shell parts)
    MAT_ROBOT_METAL,  // robot: bare polished steel (joints, neck, waist)
    MAT_ROBOT_RUBBER, // robot: dark rubber (hands, feet soles, hip balls)
    MAT_ROBOT_EYE,    // robot: the visor, bright (emissive-looking) albedo
    MAT_CRATE,        // room: painted steel crates
    MAT_PIPE,         // room and corridor: painted, rusting pipes
    MAT_FRAME,        // the doorway frame: hazard stripes, rivets
    MAT_LAMP,         // light fittings: a diffuser that glows with its light (MAT_LAMP + light)
    MATERIAL_COUNT
};
static_assert(MAT_ROBOT_EYE == LAYOUT_MAT_ROBOT_EYE, "shaders/layout.glsl: the glowing visor");

// Robot materials carry no normal map: their normal layer is flat (128,128,255).
// Robot UVs put chamfer faces on the stripe u in [ROBOT_STRIPE_U, 1] of the robot textures.
#define ROBOT_STRIPE_U 0.875f

// ---- PRNG (seeded, integer; identical on every platform) -------------------------------------
struct Rng {
    unsigned state;
};
void rng_seed(Rng& rng, unsigned seed);
unsigned rng_next(Rng& rng);   // xorshift32 step
float rng_float(Rng& rng);     // [0, 1), 24 bits
unsigned hash_u32(unsigned x); // integer mixing hash (for lattice noise, per-brick colours)

// ---- textures --------------------------------------------------------------------------------
// Writes TEXTURE_SIZE^2 RGBA8 texels into each of the three maps (the caller allocates):
//   albedo:  rgb = base colour, sRGB-encoded (upload as GL_SRGB8_ALPHA8), a = metalness
//   surface: r = metalness, g = roughness (perceptual, the shader squares it), b = height, a = 255
//   normal:  tangent-space normal * 0.5 + 0.5 (x along +u, y along +v), a = roughness
// The renderer uploads the albedo and normal maps only (render/materials.h): their alphas carry
// what the shading reads of the surface map.
// Row y of a map is texture v = (y + 0.5) / TEXTURE_SIZE (upload row 0 first).
void content_generate_texture(int material, unsigned char* albedo, unsigned char* surface,
                              unsigned char* normal);

// Tangent-space normal at texel (x, y) of a size x size height map (wrapping at the edges),
// thesis 3.2: a = (2, 0, (right - left) * strength), b = (0, 2, (up - down) * strength),
// n = normalize(a x b). `strength` is the height 1.0 measured in texel widths.
glm::vec3 height_to_normal(const float* height, int size, int x, int y, float strength);
// The whole map, packed as RGBA8 (xyz * 0.5 + 0.5, a = 255).
void height_to_normal_map(const float* height, int size, float strength, unsigned char* normal);

// The tread-plate pattern's period in texels, and the mortar geometry of the bricks (texels).
#define TREAD_PERIOD (TEXTURE_SIZE / 8)
#define BRICK_WIDTH  (TEXTURE_SIZE / 4)
#define BRICK_HEIGHT (TEXTURE_SIZE / 16)

// ---- geometry helpers --------------------------------------------------------------------------
// Tangent of a triangle from positions and texture coordinates, eq. 2.15 (not normalised:
// T = (dV2 * E1 - dV1 * E2) / (dU1 * dV2 - dU2 * dV1), E1 = p1 - p0, E2 = p2 - p0).
glm::vec3 triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 uv0, glm::vec2 uv1,
                           glm::vec2 uv2);

// Sums, into every vertex from `first_vertex` on, the cross product of the edges of each
// triangle from index `first_index` on that uses it (area weighted), and each triangle's tangent
// (eq. 2.15). The normals and tangents of those vertices are overwritten. Vertices shared by
// index are one smooth group; split vertices give hard edges.
void mesh_accumulate_normals(Mesh& mesh, int first_vertex, int first_index);
// Normalises the sums and makes each tangent orthogonal to its normal (Gram-Schmidt).
void mesh_finish_normals(Mesh& mesh, int first_vertex);
// Rotates (orthonormal `rotation`) and moves vertices from `first_vertex` on.
void mesh_transform(Mesh& mesh, int first_vertex, const glm::mat3& rotation, glm::vec3 offset);

// Sweep generator (thesis 3.3): `rings` rings of `points` points around the y axis at heights
// heights[i] (increasing) with radii radii[i] (> 0), no caps. Point k of a ring sits at angle
// sweep_angle(k): even points are shifted by -chamfer steps, odd ones by +chamfer, so pairs
// (2j+1, 2j+2) lie close together and their narrow face reads as a chamfered edge; with the
// half-step phase the wide face (0, 1) faces +z. Position = origin + (r sx sin a, y, r sz cos a).
// Faceted (smooth = false): every face column has its own vertices (2 per point per ring),
// so each column is one smooth group: flat around, smooth along the profile; wide faces get
// u in [0, ROBOT_STRIPE_U], chamfer faces u in [ROBOT_STRIPE_U, 1].
// Smooth: points + 1 vertices per ring (u = k / points, the seam's normals merged), one group.
// v = the ring's fraction of the profile's length, in [0, 1].
struct SweepDesc {
    int points, rings;
    const float* heights;
    const float* radii;
    float chamfer; // offset in steps (2 pi / points), 0 <= chamfer < 0.5
    float squash_x, squash_z;
    glm::vec3 origin;
    unsigned char material;
    bool smooth;
};
float sweep_angle(int point, int points, float chamfer);
// Returns the index of the first vertex it added.
int sweep_generate(Mesh& mesh, const SweepDesc& desc);

// A UV sphere (rings x segments quads), tangent along +u (east), static skinning.
void mesh_add_sphere(Mesh& mesh, glm::vec3 center, float radius, int rings, int segments,
                     unsigned char material);

// A box with bevelled edges (hand-made bodies, crates): `half` extents at the bottom, the top's
// x and z halves scaled by top_x, top_z (a tapered block). Main faces get UVs fitted to
// [0, main_u] x [0, 1], bevel faces to [main_u, 1] x [0, 1]; main_u < 0: every face gets
// world-projected UVs, -main_u metres per repeat. bevel = 0: a plain box.
void content_add_block(Mesh& mesh, glm::vec3 center, glm::vec3 half, float top_x, float top_z,
                       float bevel, float main_u, unsigned char material);

// ---- the robot -------------------------------------------------------------------------------
// L-system rewriting (thesis 2.2): every symbol with a rule is replaced by its right-hand side,
// the others are copied, `steps` times. Returns the length written to `out` (NUL-terminated),
// or -1 if `capacity` is too small.
struct LRule {
    char symbol;
    const char* replacement;
};
int lsystem_expand(const char* axiom, const LRule* rules, int rule_count, int steps, char* out,
                   int capacity);

// The robot's grammar and its interpretation into bodies: a terminal symbol is one body (which
// generator, at which joint, with what parameters); '[' / ']' push and pop the state, '|'
// mirrors it to the right side (x -> -x, left joints -> right joints); repeated symbols in one
// state count up `index` (fingers). Non-terminals left after too few steps instantiate nothing.
extern const char ROBOT_AXIOM[];
extern const LRule ROBOT_RULES[];
extern const int ROBOT_RULE_COUNT;

enum BodyKind { BODY_SWEEP, BODY_BLOCK };
struct Body {
    unsigned char part;  // row of the part table (robot.cpp)
    unsigned char kind;  // BodyKind
    unsigned char joint; // the joint the body is built around (side applied)
    unsigned char right; // 1 = mirrored to the right side
    unsigned char index; // repeat index (finger number)
};
int lsystem_bodies(const char* symbols, Body* out, int capacity);

// Builds the robot in bind pose (world space, standing on y = 0, facing +z, about 2 m tall) as
// one skinned mesh: up to 3 joints per vertex, weights summing to one. `body_starts`, if given,
// receives each body's first vertex and, after the last body, the vertex count (for tests).
void content_build_robot(Mesh& mesh, int* body_starts = 0);
// (Where its eyes are: rig_eye(), animation/rig.h.)

// ---- the room --------------------------------------------------------------------------------
// Room (x, z in [-4, 4], 4 m high) opening at z = 4 into a corridor 2.5 m wide, 3 m high, to z = 54.
// Static: weights (1, 0, 0), joints 0 (draw with identity joint matrices).
void content_build_room(Mesh& mesh);
// The lights hang in it: content/lights.h.

struct ContentInfo {
    int textures, meshes, bodies, triangles, joints, lsystem_symbols, generator_bytes;
};
// Builds (and frees) the meshes to count them.
ContentInfo content_info();
