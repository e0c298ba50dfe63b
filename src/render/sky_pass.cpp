#include "render/sky_pass.h"
#include "gl/gl_util.h"
#include "render/post_pass.h"
#include "layout.glsl"
#include "shaders.h"
#include <glm/gtc/type_ptr.hpp>

static unsigned sky_program;

bool sky_pass_init()
{
    sky_program = gl_program(shader_post_vert, shader_sky_frag);
    return sky_program != 0;
}

void sky_pass(unsigned cube, const glm::mat4& view_projection)
{
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(sky_program);
    gl.BindTextureUnit(TEX_SKY_ENVIRONMENT, cube);
    gl.UniformMatrix4fv(U_SKY_INVERSE_VIEW_PROJECTION, 1, GL_FALSE,
                        glm::value_ptr(glm::inverse(view_projection)));
    draw_full_screen_triangle();
}
