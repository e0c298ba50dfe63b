// The render targets the frame's passes draw into, owned here and resized with the window:
// the scene's HDR target at the letterboxed box's size, and the caller's framebuffer.
#pragma once
#include "gl/gl_util.h"
#include "render/viewport.h"

struct FrameTargets {
    RenderTarget hdr; // scene radiance (RGBA16F) and depth, box-sized
    unsigned output;  // the framebuffer bound when the frame began: the post pass writes it
    Viewport outer;   // the caller's viewport
    Viewport box;     // its letterboxed 16:9 rectangle
};

// Takes the bound framebuffer as the output, letterboxes `viewport`, and (re)allocates the
// targets when the box's size changed.
void frame_targets_prepare(FrameTargets& targets, const Viewport& viewport);
