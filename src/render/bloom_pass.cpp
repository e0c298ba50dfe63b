#include "render/bloom_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "render/post_pass.h"
#include "layout.glsl"
#include "shaders.h"

#if LOOK_BLOOM
static unsigned bloom_program;

bool bloom_pass_init()
{
    bloom_program = gl_program(shader_post_vert, shader_bloom_frag);
    return bloom_program != 0;
}

// One level: `source` (and `detail`, going up) filtered into `target`.
static void filter(const RenderTarget& target, unsigned source, unsigned detail, float up)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    gl.Viewport(0, 0, target.width, target.height);
    gl.BindTextureUnit(TEX_BLOOM_SOURCE, source);
    gl.BindTextureUnit(TEX_BLOOM_DETAIL, detail);
    gl.Uniform1f(U_BLOOM_UP, up);
    draw_full_screen_triangle();
}

void bloom_pass(const World&, const FrameInputs& frame, FrameTargets& targets)
{
    if (frame.passes_off & PASS_OFF_BLOOM) return; // (the post pass then mixes in the HDR itself)
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(bloom_program);
    unsigned source = targets.hdr.color;
    for (int level = 0; level < BLOOM_LEVELS; ++level) {
        filter(targets.bloom_down[level], source, 0, level ? 0.f : -1.f); // (-1: the 4x step)
        source = targets.bloom_down[level].color;
    }
    for (int level = BLOOM_LEVELS - 2; level >= 0; --level) {
        filter(targets.bloom_up[level], source, targets.bloom_down[level].color, BLOOM_TAIL);
        source = targets.bloom_up[level].color;
    }
}
#else
bool bloom_pass_init() { return true; }
void bloom_pass(const World&, const FrameInputs&, FrameTargets&) {}
#endif
