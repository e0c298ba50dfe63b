#include "render/post_pass.h"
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

void post_pass(const World&, const FrameInputs& frame, FrameTargets& targets)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, targets.output);
    const Viewport& outer = targets.outer;
    gl.Viewport(outer.x, outer.y, outer.width, outer.height);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    const Viewport& box = targets.box;
    gl.Viewport(box.x, box.y, box.width, box.height);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(post_program);
    gl.BindTextureUnit(TEX_POST_HDR, targets.hdr.color);
    gl.Uniform1f(U_POST_EXPOSURE, frame.exposure);
    draw_full_screen_triangle();
}
