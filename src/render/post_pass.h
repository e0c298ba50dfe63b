// The post pass: the HDR target tone mapped into the caller's framebuffer, black bars around
// the 16:9 box (shaders/post.frag).
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

bool post_pass_init();
void post_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);

// One triangle covering the viewport (shaders/post.vert), for every full-screen program.
void draw_full_screen_triangle();
