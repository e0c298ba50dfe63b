// The material test view of thesis fig. 2.16: a 7 x 7 grid of spheres, roughness 0 -> 1
// across, metalness 0 -> 1 down, lit by the room's probe and two point lights, the probe's
// environment behind them. The camera sits at the origin looking down -z.
#include "scenes/scene.h"
#include "config.h"
#include "content/content.h"
#include "render/sky_pass.h"

namespace {

const int GRID = 7;
const int GRID_TEXTURE_SIZE = 4;

Materials grid_materials;

void draw_sky(const World& world, const glm::mat4& view_projection)
{
    sky_pass(world.ibl.probe[LIGHT_GROUP_ROOM], view_projection);
}

} // namespace

static bool build(World& world)
{
    if (!sky_pass_init()) return false;
    grid_materials = materials_create(GRID_TEXTURE_SIZE, GRID * GRID);
    for (int row = 0; row < GRID; ++row)
        for (int col = 0; col < GRID; ++col)
            materials_upload_constant(grid_materials, row * GRID + col,
                                      glm::vec3(0.9f, 0.25f, 0.2f), float(row) / (GRID - 1),
                                      float(col) / (GRID - 1));
    materials_finish(grid_materials);
    Mesh mesh = {};
    for (int row = 0; row < GRID; ++row)
        for (int col = 0; col < GRID; ++col)
            mesh_add_sphere(mesh, glm::vec3((col - 3) * 1.2f, (3 - row) * 1.2f, -9.f), 0.5f, 24, 48,
                            (unsigned char)(row * GRID + col));
    world.materials = &grid_materials;
    world_add(world, gpu_mesh_upload(mesh), false);
    mesh_free(mesh);
    world.background = draw_sky;
    return true;
}

static void evaluate(float, FrameInputs& frame)
{
    frame = FrameInputs();
    frame.view = glm::mat4(1);
    frame.fov_y = 0.95f;
    frame.near_plane = 0.1f;
    frame.far_plane = 100.f;
    frame.lights[0] = glm::vec4(-4, 4, -4, 30);
    frame.lights[1] = glm::vec4(4, 4, -4, 30);
    frame.light_count = 2;
    frame.ibl[LIGHT_GROUP_ROOM] = 1;
    frame.probe_split = 1e9f;
    frame.exposure = EXPOSURE;
}

extern const Scene materials_scene = {"materials", build, evaluate};
