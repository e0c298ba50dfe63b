#include "render/frame_targets.h"
#include "config.h"

Viewport letterbox(const Viewport& outer)
{
    Viewport box = outer;
    if (outer.width * ASPECT_H > outer.height * ASPECT_W) {
        box.width = outer.height * ASPECT_W / ASPECT_H;
        box.x += (outer.width - box.width) / 2;
    } else {
        box.height = outer.width * ASPECT_H / ASPECT_W;
        box.y += (outer.height - box.height) / 2;
    }
    return box;
}

// (Re)allocates `target` at `width` x `height` (at least 1 x 1) unless it has that size.
static void fit(RenderTarget& target, GLenum format, int width, int height, bool depth)
{
    width += !width, height += !height;
    if (target.width == width && target.height == height && target.framebuffer) return;
    if (target.framebuffer) gl_render_target_free(target);
    target = gl_render_target(format, width, height, depth);
}

void frame_targets_prepare(FrameTargets& t, const Viewport& viewport)
{
    int output = 0;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &output);
    t.output = unsigned(output);
    t.outer = viewport;
    t.box = letterbox(viewport);
    int w = t.box.width, h = t.box.height;
    fit(t.hdr, GL_RGBA16F, w, h, true);
#if LOOK_FXAA
    fit(t.ldr, GL_RGBA8, w, h, false);
#endif
#if LOOK_BLOOM
    for (int level = 0; level < BLOOM_LEVELS; ++level) {
        fit(t.bloom_down[level], GL_RGBA16F, w >> (level + 2), h >> (level + 2), false);
        fit(t.bloom_up[level], GL_RGBA16F, w >> (level + 2), h >> (level + 2), false);
    }
#endif
}
