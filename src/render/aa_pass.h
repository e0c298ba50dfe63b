// Post anti-aliasing (issue 13): FXAA-class, on the display-encoded image the post pass left
// (FrameTargets::ldr, luma in alpha), into the caller's framebuffer (shaders/fxaa.frag). Chosen
// over MSAA on the HDR target: it costs one full-screen pass of five taps (nine on edges), where
// 4x MSAA would quadruple the HDR target's and the depth's memory and traffic on llvmpipe and
// still leave the shading's own aliasing; the measured figures are in README ("The look").
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

bool aa_pass_init();
void aa_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);
