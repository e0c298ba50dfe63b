// The look's defaults for a frame, which a scene's evaluate may take (scene_from_story does):
// the exposure for the space the camera is in, and the visor's glow.
#pragma once
#include <glm/glm.hpp>

// Exposure keyed by space rather than adapted from the frame's mean luminance: each instant
// renders alone (seeking, the goldens, the capture), with no state carried between frames, and
// the reveal stays a reveal (an adaptation would undo the lamps brightening the view as they
// switch on). Spaces: the room, the corridor dark or lit (`corridor_lit`: the corridor lights'
// share on, 0..1); the corridor's weight is the share of the view it takes: all of it past the
// doorway, from the room the doorway's share of the view when the camera (looking along unit
// `forward`) faces it. Blended in log space. Keys in src/config.h (EXPOSURE_*), measured to
// bring each space's log-average luminance near mid-grey (the figures in README, "The look").
float look_exposure(glm::vec3 eye, glm::vec3 forward, float corridor_lit);
// 1 while the camera is in the robot's eyes (the robot's view: the story's camera then sits at
// rig_eye() carried by the head), falling to 0 as it moves a metre away.
float look_visor_glow(glm::vec3 eye, const glm::mat4* joints);
