#include "render/aa_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "render/post_pass.h"
#include "layout.glsl"
#include "shaders.h"

#if LOOK_FXAA
static unsigned aa_program;

bool aa_pass_init()
{
    aa_program = gl_program(shader_post_vert, shader_fxaa_frag);
    return aa_program != 0;
}

void aa_pass(const World&, const FrameInputs& frame, FrameTargets& targets)
{
    if (frame.passes_off & PASS_OFF_AA) return; // (the post pass wrote the output itself)
    post_output_begin(targets);
    gl.UseProgram(aa_program);
    gl.BindTextureUnit(TEX_AA_SOURCE, targets.ldr.color);
    draw_full_screen_triangle();
}
#else
bool aa_pass_init() { return true; }
void aa_pass(const World&, const FrameInputs&, FrameTargets&) {}
#endif
