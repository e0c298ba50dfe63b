// Shadows from the point lights (issue 13): omnidirectional shadow maps, one depth cube per light
// in a cube map array (World::shadow_cubes), holding the distance to the nearest surface over
// SHADOW_FAR. The static drawables are rendered once at precalc (shadow_bake); per frame the
// shadow pass copies the static cubes of the SHADOW_CASTERS lights that light the robot most
// into spare cubes and adds the robot there, only into the faces its bounding sphere touches.
// The scene program looks the cubes up with a PCF kernel (shaders/scene.frag). Lights that are
// off get no robot and cost the scene program nothing (it skips them).
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

bool shadow_pass_init();
// Renders the static drawables into a cube per World::shadow_lights (none: no cubes).
void shadow_bake(World& world);
void shadow_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);

// The robot's bounding sphere (xyz centre, w radius) from the skinning matrices: what the
// shadow pass culls faces with and picks its lights by.
glm::vec4 shadow_robot_bounds(const glm::mat4* joints);
// The lights (indices < count) whose cubes carry the robot this frame, best first: those that
// are on, by intensity / distance^2 at the robot's centre, at most SHADOW_CASTERS; returns how
// many.
int shadow_pick_casters(const glm::vec4* lights, int count, glm::vec3 robot, int* picked);
// Whether the 90-degree frustum of cube face `face` seen from the origin meets the sphere at
// `centre` (relative to the light) of radius `radius` (conservative: may say yes wrongly near
// the frustum's edges, never no wrongly).
bool shadow_face_sees(int face, glm::vec3 centre, float radius);
