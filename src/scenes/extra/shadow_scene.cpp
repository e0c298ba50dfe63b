// The shadow test scene (issue 13): a sphere above a plane, lit by one point light and the
// room's probe, seen from straight above. T in [0, 1): the light on; from 1: the light off (the
// image based light alone, what the umbra must keep). tests/unit/test_look.cpp measures the
// umbra's place, the lit and shadowed levels, the penumbra and the lit plane's smoothness.
#include "scenes/scene.h"
#include "config.h"
#include "content/content.h"
#include <glm/gtc/matrix_transform.hpp>

namespace {

Materials grey;

} // namespace

extern const glm::vec3 SHADOW_SCENE_LIGHT(1.2f, 4.f, 0.6f);
extern const glm::vec4 SHADOW_SCENE_SPHERE(0, 1.f, 0, 0.5f);
extern const glm::vec3 SHADOW_SCENE_EYE(0, 7.f, 0);
extern const float SHADOW_SCENE_FOV = 0.9f;

static bool build(World& world)
{
    grey = materials_create(4, 1);
    materials_upload_constant(grey, 0, glm::vec3(0.5f), 0, 0.8f);
    materials_finish(grey);
    Mesh mesh = {};
    mesh_add_quad(mesh, glm::vec3(-6, 0, 6), glm::vec3(12, 0, 0), glm::vec3(0, 0, -12), 1, 0);
    mesh_add_sphere(mesh, glm::vec3(SHADOW_SCENE_SPHERE), SHADOW_SCENE_SPHERE.w, 32, 64, 0);
    world.materials = &grey;
    world_add(world, gpu_mesh_upload(mesh), false);
    mesh_free(mesh);
    world.shadow_lights[0] = SHADOW_SCENE_LIGHT;
    world.shadow_light_count = 1;
    return true;
}

static void evaluate(float time, FrameInputs& frame)
{
    frame = FrameInputs();
    frame.eye = SHADOW_SCENE_EYE;
    frame.view = glm::lookAt(SHADOW_SCENE_EYE, glm::vec3(0), glm::vec3(0, 0, -1));
    frame.fov_y = SHADOW_SCENE_FOV;
    frame.near_plane = 0.1f;
    frame.far_plane = 20.f;
    frame.lights[0] = glm::vec4(SHADOW_SCENE_LIGHT, time < 1 ? 20.f : 0.f);
    frame.light_count = 1;
    frame.ibl[LIGHT_GROUP_ROOM] = 1;
    frame.probe_split = 1e9f;
    frame.exposure = 1;
}

extern const Scene shadow_scene = {"shadow", build, evaluate};
