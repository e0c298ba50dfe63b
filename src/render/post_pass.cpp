#include "render/post_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "layout.glsl"
#include "shaders.h"

static unsigned post_program, empty_vertex_array;

bool post_pass_init()
{
    post_program = gl_program(shader_post_vert, shader_post_frag);
    gl.CreateVertexArrays(1, &empty_vertex_array);
    return post_program != 0;
}

void draw_full_screen_triangle()
{
    gl.BindVertexArray(empty_vertex_array);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void post_output_begin(const FrameTargets& targets)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, targets.output);
    const Viewport& outer = targets.outer;
    gl.Viewport(outer.x, outer.y, outer.width, outer.height);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    const Viewport& box = targets.box;
    gl.Viewport(box.x, box.y, box.width, box.height);
    gl.Disable(GL_DEPTH_TEST);
}

void post_pass(const World&, const FrameInputs& frame, FrameTargets& targets)
{
#if LOOK_FXAA
    // Into the AA pass's source, box-sized (with the edit mode's AA switch off, out at once).
    if (!(frame.passes_off & PASS_OFF_AA)) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, targets.ldr.framebuffer);
        gl.Viewport(0, 0, targets.box.width, targets.box.height);
        gl.Disable(GL_DEPTH_TEST);
    } else
#endif
        post_output_begin(targets);
    gl.UseProgram(post_program);
    gl.BindTextureUnit(TEX_POST_HDR, targets.hdr.color);
    // With the edit mode's bloom switch off, the HDR target stands in for the glow: the mix of
    // the radiance with itself is the radiance (no shader switch needed).
    gl.BindTextureUnit(TEX_POST_BLOOM, frame.passes_off & PASS_OFF_BLOOM
                                           ? targets.hdr.color
                                           : targets.bloom_up[0].color);
    gl.Uniform1f(U_POST_EXPOSURE, frame.exposure);
    gl.Uniform1f(U_POST_TIME, frame.music_time);
    draw_full_screen_triangle();
}
