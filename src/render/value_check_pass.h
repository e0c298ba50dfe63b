// The NaN / Inf / absurd-value marker pass (issue 13, issue 15 item 8): a debug pass of the
// builds with INTRO_HOST_GL, off until the runner switches it on (`intro-headless check`,
// `render --mark-values`). It scans the HDR target and the bloom's glow after the bloom pass,
// counts bad texels (shaders/value_check.comp) and paints them magenta.
#pragma once
#include "config.h"
#include "render/frame_inputs.h"
#include "render/frame_targets.h"
#include "render/world.h"

#if INTRO_HOST_GL
struct ValueCounts {
    unsigned nan, inf, negative, huge; // texels with any channel so (a texel may count twice)
};
// Switches the pass on (compiling its program the first time) or off; false if it failed.
bool value_check_enable(bool on);
void value_check_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);
// The counts since the previous call (reading them back waits for the GPU).
ValueCounts value_check_take();
// Scans one RGBA16F texture now, as the pass does (for the tests).
void value_check_texture(unsigned texture, int width, int height);
#endif
