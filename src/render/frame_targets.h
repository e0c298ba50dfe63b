// The render targets the frame's passes draw into, owned here and resized with the window:
// the scene's HDR target at the letterboxed box's size, and the caller's framebuffer.
#pragma once
#include "gl/gl_util.h"
#include "render/viewport.h"
#include "config.h"
#include "layout.glsl"

struct FrameTargets {
    RenderTarget hdr; // scene radiance (RGBA16F) and depth, box-sized
    unsigned output;  // the framebuffer bound when the frame began: the post pass writes it
    Viewport outer;   // the caller's viewport
    Viewport box;     // its letterboxed 16:9 rectangle
    // ---- the look (issue 13) ----
    // Bloom: the down chain (level 0 a quarter of the box's size) and the up chain (up[0] is the glow
    // the post pass mixes in); the post pass's display-encoded image the AA pass reads.
    RenderTarget bloom_down[BLOOM_LEVELS], bloom_up[BLOOM_LEVELS];
    RenderTarget ldr;
    // The shadow pass's answer for this frame: light i's cube in World::shadow_cubes, plus 1
    // (0: unshadowed).
    float light_shadow[LIGHT_MAX];
};

// Takes the bound framebuffer as the output, letterboxes `viewport`, and (re)allocates the
// targets when the box's size changed.
void frame_targets_prepare(FrameTargets& targets, const Viewport& viewport);
