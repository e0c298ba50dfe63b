// Ambient occlusion of the static geometry, baked at precalc on the GPU (issue 13): the scene's
// static drawables voxelised into an occupancy volume over World::occlusion_min..max (AO_VOXEL
// per voxel, R8: 1 = solid), surfaces thickened behind them so that walls and floors read as
// solid at the coarse mips, then a mip chain (the mean occupancy of ever larger cells). The
// scene program traces one cone along the normal through the mips (shaders/scene.frag); the
// robot's occlusion is analytic, per frame (spheres, src/render/scene_pass.cpp).
#pragma once
#include "render/world.h"

bool occlusion_init();
// Fills World::occlusion (0 where the box is empty) and grows World::occlusion_max to the
// voxels' extent.
void occlusion_bake(World& world);
// The volume's size in voxels for a box (each side a multiple of 8 voxels, so that the first
// three mips halve exactly).
glm::ivec3 occlusion_dimensions(glm::vec3 box_min, glm::vec3 box_max);
