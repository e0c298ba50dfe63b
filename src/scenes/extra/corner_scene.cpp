// The ambient occlusion test scene (issue 13): a floor meeting two walls in a corner, a box on
// the floor near them, lit by the room's probe alone (ambient occlusion darkens only the image
// based light), seen from above and in front of the corner. tests/unit/test_look.cpp measures
// how much darker the corner and the box's foot are than the open floor, and that the occlusion
// never brightens anything.
#include "scenes/scene.h"
#include "config.h"
#include "content/content.h"
#include <glm/gtc/matrix_transform.hpp>

namespace {

Materials grey;

} // namespace

extern const glm::vec3 CORNER_SCENE_BOX(1.3f, 0.3f, 1.3f); // centre; half size 0.3 m
extern const glm::vec3 CORNER_SCENE_EYE(3.2f, 4.5f, 3.2f);

static bool build(World& world)
{
    grey = materials_create(4, 1);
    materials_upload_constant(grey, 0, glm::vec3(0.6f), 0, 0.9f);
    materials_finish(grey);
    Mesh mesh = {};
    mesh_add_quad(mesh, glm::vec3(0), glm::vec3(0, 0, 4), glm::vec3(4, 0, 0), 1, 0); // floor
    mesh_add_quad(mesh, glm::vec3(0), glm::vec3(0, 3, 0), glm::vec3(0, 0, 4), 1, 0); // x = 0
    mesh_add_quad(mesh, glm::vec3(0), glm::vec3(4, 0, 0), glm::vec3(0, 3, 0), 1, 0); // z = 0
    content_add_block(mesh, CORNER_SCENE_BOX, glm::vec3(0.3f), 1, 1, 0, 1, 0);
    world.materials = &grey;
    world_add(world, gpu_mesh_upload(mesh), false);
    mesh_free(mesh);
    world.occlusion_min = glm::vec3(-1);
    world.occlusion_max = glm::vec3(5, 4, 5);
    return true;
}

static void evaluate(float, FrameInputs& frame)
{
    frame = FrameInputs();
    frame.eye = CORNER_SCENE_EYE;
    frame.view = glm::lookAt(CORNER_SCENE_EYE, glm::vec3(0.9f, 0, 0.9f), glm::vec3(0, 1, 0));
    frame.fov_y = 0.9f;
    frame.near_plane = 0.1f;
    frame.far_plane = 20.f;
    frame.light_count = 0;
    frame.ibl[LIGHT_GROUP_ROOM] = 1;
    frame.probe_split = 1e9f;
    frame.exposure = 1;
}

extern const Scene corner_scene = {"corner", build, evaluate};
