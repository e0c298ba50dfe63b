// The room and the corridor (thesis 3.6: built by hand from quads and boxes), plus what the
// thesis lacked (chapter 5): crates, pipes from the sweep generator, a doorway frame and the
// light fittings. Metres, y up, floor at y = 0; the robot stands at the origin facing +z.
#include "content/content.h"
#include "content/lights.h"
#include "content/room_dimensions.h"
#include <math.h>
#include <string.h>

static const float ROOM = ROOM_HALF;
static const float CW = CORRIDOR_HALF_W, CH = CORRIDOR_H, CEND = CORRIDOR_END;

// A vertical wall from a to b (x, z), y0..y1, facing (b - a) x up.
static void wall(Mesh& m, float ax, float az, float bx, float bz, float y0, float y1)
{
    mesh_add_quad(m, glm::vec3(ax, y0, az), glm::vec3(bx - ax, 0, bz - az),
                  glm::vec3(0, y1 - y0, 0), BRICK_UV_SCALE, MAT_BRICK);
}

// A pipe from `from` to `to` (sweep generator, smooth, along y, then turned): flanges every
// `spacing` metres; the texture repeats every 0.5 m along it.
static void pipe(Mesh& m, glm::vec3 from, glm::vec3 to, float radius, float spacing)
{
    float length = glm::length(to - from);
    float heights[128], radii[128];
    int n = 0;
    heights[n] = 0, radii[n++] = radius;
    for (float f = spacing * 0.5f; f < length - 0.1f && n < 120; f += spacing) {
        const float dy[4] = {-0.04f, -0.025f, 0.025f, 0.04f}, dr[4] = {1, 1.5f, 1.5f, 1};
        for (int k = 0; k < 4; ++k) heights[n] = f + dy[k], radii[n++] = radius * dr[k];
    }
    heights[n] = length, radii[n++] = radius;
    int first = m.vertex_count;
    SweepDesc d = {12, n, heights, radii, 0, 1, 1, glm::vec3(0), MAT_PIPE, true};
    sweep_generate(m, d);
    for (int i = first; i < m.vertex_count; ++i) m.vertices[i].uv.y *= length / 0.5f;
    // Basis with the pipe's axis as y.
    glm::vec3 y = (to - from) / length;
    glm::vec3 x =
        glm::normalize(glm::cross(fabsf(y.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), y));
    mesh_transform(m, first, glm::mat3(x, y, glm::cross(x, y)), from);
}

// A crate of half size h at (x, z) on height `base`, turned by `angle` about y.
static void crate(Mesh& m, float x, float base, float z, float h, float angle)
{
    int first = m.vertex_count;
    content_add_block(m, glm::vec3(0), glm::vec3(h), 1, 1, 0.02f, 1, MAT_CRATE);
    float c = cosf(angle), s = sinf(angle);
    mesh_transform(m, first, glm::mat3(c, 0, -s, 0, 1, 0, s, 0, c), glm::vec3(x, base + h, z));
}

void content_build_room(Mesh& m)
{
    // Floor (+y) and ceiling (-y) of the room and of the corridor: tread plate.
    mesh_add_quad(m, glm::vec3(-ROOM, 0, -ROOM), glm::vec3(0, 0, 2 * ROOM),
                  glm::vec3(2 * ROOM, 0, 0), TREAD_UV_SCALE, MAT_TREAD_PLATE);
    mesh_add_quad(m, glm::vec3(-ROOM, ROOM_H, -ROOM), glm::vec3(2 * ROOM, 0, 0),
                  glm::vec3(0, 0, 2 * ROOM), TREAD_UV_SCALE, MAT_TREAD_PLATE);
    // The corridor's long faces in MESH_SLICE lengths, so that the renderer can light each
    // length with the lamps that reach it (render/gpu_mesh.h); their UVs continue across.
    for (float z = ROOM; z < CEND - 0.01f; z += MESH_SLICE) {
        glm::vec3 along(0, 0, glm::min(MESH_SLICE, CEND - z));
        mesh_add_quad(m, glm::vec3(-CW, 0, z), along, glm::vec3(2 * CW, 0, 0), TREAD_UV_SCALE,
                      MAT_TREAD_PLATE);
        mesh_add_quad(m, glm::vec3(-CW, CH, z), glm::vec3(2 * CW, 0, 0), along, TREAD_UV_SCALE,
                      MAT_TREAD_PLATE);
        wall(m, -CW, z + along.z, -CW, z, 0, CH);
        wall(m, CW, z, CW, z + along.z, 0, CH);
    }
    // Brick walls, all facing in; the front wall (z = 4) leaves the corridor's mouth open.
    wall(m, -ROOM, -ROOM, ROOM, -ROOM, 0, ROOM_H);
    wall(m, -ROOM, ROOM, -ROOM, -ROOM, 0, ROOM_H);
    wall(m, ROOM, -ROOM, ROOM, ROOM, 0, ROOM_H);
    wall(m, ROOM, ROOM, CW, ROOM, 0, ROOM_H);
    wall(m, -CW, ROOM, -ROOM, ROOM, 0, ROOM_H);
    wall(m, CW, ROOM, -CW, ROOM, CH, ROOM_H);
    wall(m, CW, CEND, -CW, CEND, 0, CH);
    // Doorway frame at the corridor's mouth: two posts and a lintel, hazard stripes (world UVs).
    for (int s = -1; s <= 1; s += 2)
        content_add_block(m, glm::vec3(s * (CW - 0.1f), CH * 0.5f, ROOM),
                          glm::vec3(0.12f, CH * 0.5f, 0.15f), 1, 1, 0.02f, -1.0f, MAT_FRAME);
    content_add_block(m, glm::vec3(0, CH - 0.12f, ROOM), glm::vec3(CW + 0.02f, 0.12f, 0.15f), 1, 1,
                      0.02f, -1.0f, MAT_FRAME);
    // Pipes: two risers in the room's corners, one along the back wall, two down the corridor.
    pipe(m, glm::vec3(3.75f, 0, -3.6f), glm::vec3(3.75f, ROOM_H, -3.6f), 0.09f, 1.6f);
    pipe(m, glm::vec3(-3.74f, 0, 3.0f), glm::vec3(-3.74f, ROOM_H, 3.0f), 0.07f, 1.6f);
    pipe(m, glm::vec3(-ROOM, 3.5f, -3.86f), glm::vec3(ROOM, 3.5f, -3.86f), 0.08f, 2.0f);
    // (their open ends hide in the doorway's lintel and in the end wall)
    pipe(m, glm::vec3(-1.1f, 2.86f, ROOM - 0.1f), glm::vec3(-1.1f, 2.86f, CEND), 0.06f, 3.0f);
    pipe(m, glm::vec3(1.08f, 2.85f, ROOM - 0.1f), glm::vec3(1.08f, 2.85f, CEND), 0.08f, 3.0f);
    // Crates: a stack in the back-left corner, two on the right.
    crate(m, -3.1f, 0, -3.1f, 0.5f, 0);
    crate(m, -3.05f, 1.0f, -3.05f, 0.35f, 0.45f);
    crate(m, -1.95f, 0, -3.25f, 0.4f, -0.2f);
    crate(m, 3.0f, 0, 2.4f, 0.45f, 0.17f);
    crate(m, 3.15f, 0, 1.35f, 0.3f, -0.3f);
    // Light fittings: diffusers on the ceiling, above each point light. Light i's fixture
    // carries material MAT_LAMP + i: it samples the lamp layer and glows with light i
    // (render/materials.h, shaders/scene.frag), no vertex field needed.
    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        float top = lights[i].fixture == FIXTURE_ROOM_PANEL ? ROOM_H : CH;
        glm::vec3 half = light_fixture_half(lights[i].fixture);
        glm::vec3 at = lights[i].position;
        content_add_block(m, glm::vec3(at.x, top - half.y, at.z), half, 1, 1, 0.01f, 1,
                          (unsigned char)(MAT_LAMP + i));
    }
}

int robot_table_bytes();
int texture_table_bytes();

ContentInfo content_info()
{
    ContentInfo info;
    Mesh robot, room;
    memset(&robot, 0, sizeof robot);
    memset(&room, 0, sizeof room);
    content_build_robot(robot);
    content_build_room(room);
    char symbols[256];
    info.lsystem_symbols = lsystem_expand(ROBOT_AXIOM, ROBOT_RULES, ROBOT_RULE_COUNT,
                                          ROBOT_LSYSTEM_STEPS, symbols, sizeof symbols);
    Body bodies[64];
    info.bodies = lsystem_bodies(symbols, bodies, 64);
    info.textures = MATERIAL_COUNT;
    info.meshes = 2;
    info.triangles = (robot.index_count + room.index_count) / 3;
    unsigned used = 0; // joints the robot's skin uses
    for (int i = 0; i < robot.vertex_count; ++i)
        for (int k = 0; k < 3; ++k)
            if (robot.vertices[i].weights[k] > 0) used |= 1u << robot.vertices[i].joints[k];
    info.joints = 0;
    for (; used; used &= used - 1) ++info.joints;
    info.generator_bytes = robot_table_bytes() + texture_table_bytes();
    mesh_free(robot);
    mesh_free(room);
    return info;
}
