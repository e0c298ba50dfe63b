// Scenes as a table: each scene is one file defining its `const Scene`, and one row of the
// table (scene_table.cpp). The intro is row 0 and the only row of the compo exe; the test
// scenes live in src/scenes/extra/, translation units only the builds with INTRO_EXTRA_SCENES
// compile (src/config.h). Adding a test scene: a file in extra/, its row (and extern line) in
// the table, its rows in tests/golden/manifest.txt.
#pragma once
#include "animation/story.h"
#include "render/frame_inputs.h"
#include "render/world.h"

struct Scene {
    const char* name; // as `intro-headless --scene NAME` takes it
    // At precalc, once the content is generated and the lighting precomputed: what this scene
    // draws (world_add, the background) and whatever only it needs (its own meshes or material
    // layers, programs). False if that failed.
    bool (*build)(World& world);
    // Per frame: everything the passes need for the instant `time` (seconds, within the
    // timeline [0, intro::duration()]).
    void (*evaluate)(float time, FrameInputs& frame);
};

extern const Scene* const SCENES[];
extern const int SCENE_COUNT;
// The row named `name`, or null.
const Scene* scene_find(const char* name);

// ---- what the scenes share (scene_common.cpp) ---------------------------------------------
// The drawables of the generated content: the room (static) and the robot (skinned), with the
// content's material layers.
void scene_add_content(World& world);
// Camera, skeleton and lights from the story's frame: the light table's lights at the story's
// intensities, each probe scaled by its group's share of what it was lit with.
void scene_from_story(const StoryFrame& story, FrameInputs& frame);
// The light table's lights at `intensity[i]` into the frame (and the probes' scales).
void scene_set_lights(const float* intensity, FrameInputs& frame);
