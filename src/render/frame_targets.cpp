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

void frame_targets_prepare(FrameTargets& t, const Viewport& viewport)
{
    int output = 0;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &output);
    t.output = unsigned(output);
    t.outer = viewport;
    t.box = letterbox(viewport);
    if (t.hdr.width != t.box.width || t.hdr.height != t.box.height) {
        if (t.hdr.framebuffer) gl_render_target_free(t.hdr);
        t.hdr = gl_render_target(GL_RGBA16F, t.box.width, t.box.height, true);
    }
}
