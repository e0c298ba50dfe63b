// The generated content on its own, independent of the story: the robot in bind pose with
// every light on, from fixed cameras: [0, 1) the front, [1, 2) the side, from 2 a close-up of
// the tread-plate floor meeting the brick wall.
#include "scenes/scene.h"
#include <glm/gtc/matrix_transform.hpp>

static bool build(World& world)
{
    scene_add_content(world);
    return true;
}

static void evaluate(float time, FrameInputs& frame)
{
    static const float cameras[3][6] = {
        // eye xyz, target xyz
        {0.f, 1.3f, 3.2f, 0.f, 1.0f, 0.f},       // front: the robot faces +z
        {3.0f, 1.2f, 0.4f, 0.f, 1.0f, 0.f},      // side
        {-2.2f, 0.9f, 1.0f, -3.9f, 0.15f, 1.6f}, // close-up: tread plate meeting the brick wall
    };
    StoryFrame story;
    story_evaluate(time, story);
    const float* c = cameras[time < 1 ? 0 : time < 2 ? 1 : 2];
    story.eye = glm::vec3(c[0], c[1], c[2]);
    story.view = glm::lookAt(story.eye, glm::vec3(c[3], c[4], c[5]), glm::vec3(0, 1, 0));
    story.fov_y = 0.9f;
    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) story.light_intensity[i] = lights[i].intensity;
    for (int j = 0; j < JOINT_COUNT; ++j) story.joints[j] = glm::mat4(1); // bind pose
    scene_from_story(story, frame);
}

extern const Scene robot_scene = {"robot", build, evaluate};
