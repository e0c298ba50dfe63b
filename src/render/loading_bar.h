// The precalc's progress bar, drawn straight into the bound framebuffer with scissored clears
// (no program: it shows before any shader is compiled).
#pragma once
#include "render/viewport.h"

void loading_bar_draw(float fraction, const Viewport& viewport);
