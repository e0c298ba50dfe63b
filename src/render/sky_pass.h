// The sky: an environment cube seen through the camera, as a scene's background
// (World::background). Only the material test scene has one.
#pragma once
#include <glm/glm.hpp>

bool sky_pass_init();
// Draws `cube` behind everything (depth test off, nothing written to depth).
void sky_pass(unsigned cube, const glm::mat4& view_projection);
