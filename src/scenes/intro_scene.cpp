// The intro: the generated content played by the story's timeline (src/animation/story.cpp).
#include "scenes/scene.h"

static bool build(World& world)
{
    scene_add_content(world);
    return true;
}

static void evaluate(float time, FrameInputs& frame)
{
    StoryFrame story;
    story_evaluate(time, story);
    scene_from_story(story, frame);
}

extern const Scene intro_scene = {"intro", build, evaluate};
