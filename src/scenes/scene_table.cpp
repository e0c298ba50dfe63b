// The scene table: a row per scene (scene.h); row 0 is the intro, the compo exe's only one.
#include "scenes/scene.h"
#include "config.h"

extern const Scene intro_scene;
#if INTRO_EXTRA_SCENES // src/scenes/extra/
extern const Scene materials_scene, robot_scene;
extern const Scene shadow_scene, corner_scene; // the look's test scenes
#endif

const Scene* const SCENES[] = {
    &intro_scene,
#if INTRO_EXTRA_SCENES
    &materials_scene,
    &robot_scene,
    &shadow_scene,
    &corner_scene,
#endif
};
const int SCENE_COUNT = sizeof SCENES / sizeof SCENES[0];
