// The probe pass (thesis 3.1: the environment probe): the world's room seen from a light
// group's probe point into the six faces of a cube map, lit by that group's lights alone at
// full intensity and no image based light. Precompute calls it once per group.
#pragma once
#include "render/world.h"

// Renders into mip 0 of the RGBA16F cube `cube` (`size`^2 faces, full mip chain), then
// generates its mips.
void probe_pass(const World& world, int group, unsigned cube, int size);
