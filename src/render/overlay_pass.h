// The overlay pass, after the post pass: the frame's text (the title and credits cards, the robot's
// view readouts) from the procedural font, then the robot's view frame, the flash of a cut and
// the fade to or from black, blended over the tone-mapped picture in the letterboxed box
// (shaders/overlay.vert, overlay_text.frag, overlay.frag).
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

// Compiles the programs and turns the font into its distance layers; false if that failed.
bool overlay_pass_init();
void overlay_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);
