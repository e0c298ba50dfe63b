// The post pass: the HDR target (with the bloom mixed in) tone mapped and graded (shaders/
// post.frag): into the AA pass's source where LOOK_FXAA is on, else into the caller's
// framebuffer with black bars around the 16:9 box.
#pragma once
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

bool post_pass_init();
void post_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);

// One triangle covering the viewport (shaders/post.vert), for every full-screen program.
void draw_full_screen_triangle();
// Binds the caller's framebuffer, clears it (the bars) and sets the viewport to the box, depth
// test off: for the pass that writes the frame's final pixels.
void post_output_begin(const FrameTargets& targets);
