#include "scenes/scene.h"
#include "config.h"
#include "content/room_dimensions.h"
#include "render/look.h"
#include <string.h>

const Scene* scene_find(const char* name)
{
    for (int i = 0; i < SCENE_COUNT; ++i)
        if (!strcmp(SCENES[i]->name, name)) return SCENES[i];
    return 0;
}

void scene_add_content(World& world)
{
    world.materials = &world.content_materials;
    world_add(world, world.room, false);
    world_add(world, world.robot, true);
    // The look: every light of the table casts shadows; the occlusion volume spans the room and
    // the corridor (a metre of margin, its low corner on whole metres so that the floor and the
    // room's walls fall on the coarsest mip's cell boundaries).
    const Light* table = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) world.shadow_lights[i] = table[i].position;
    world.shadow_light_count = LIGHT_COUNT;
    world.light_range = LIGHT_RANGE;
    world.occlusion_min = glm::vec3(-ROOM_HALF - 1, -1, -ROOM_HALF - 1);
    world.occlusion_max = glm::vec3(ROOM_HALF + 1, ROOM_H + 1, CORRIDOR_END + 1);
}

void scene_set_lights(const float* intensity, FrameInputs& frame)
{
    const Light* table = light_table();
    float on[LIGHT_GROUP_COUNT] = {};
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        frame.lights[i] = glm::vec4(table[i].position, intensity[i]);
        on[table[i].group] += intensity[i];
    }
    frame.light_count = LIGHT_COUNT;
    for (int g = 0; g < LIGHT_GROUP_COUNT; ++g) {
        float full = light_group_full_intensity(g);
        frame.ibl[g] = full > 0 ? on[g] / full : 0;
    }
    frame.probe_split = LIGHT_GROUP_SPLIT_Z;
}

void scene_from_story(const StoryFrame& story, FrameInputs& frame)
{
    frame = FrameInputs(); // what the story does not set stays off (the overlay, for one)
    frame.eye = story.eye;
    frame.view = story.view;
    frame.fov_y = story.fov_y;
    frame.near_plane = 0.05f;
    frame.far_plane = 100.f;
    memcpy(frame.joints, story.joints, sizeof frame.joints);
    scene_set_lights(story.light_intensity, frame);
    // The look's defaults (render/look.h): exposure by the camera's space, the visor's glow.
    glm::vec3 forward = -glm::vec3(frame.view[0][2], frame.view[1][2], frame.view[2][2]);
    frame.exposure = look_exposure(frame.eye, forward, frame.ibl[LIGHT_GROUP_CORRIDOR]);
    frame.visor_glow = look_visor_glow(frame.eye, frame.joints);
}
