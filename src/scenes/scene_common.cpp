#include "scenes/scene.h"
#include "config.h"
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
    frame.exposure = EXPOSURE;
}
