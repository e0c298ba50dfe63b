#include "gl/gl_util.h"
#include "core/log.h"
#include "core/stats.h"
#include "core/edit.h"

static unsigned compile_stage(unsigned program, GLenum stage, const char* source)
{
    STAT(for (const char* c = source; *c; ++c) intro_stats.shader_bytes++);
    unsigned shader = gl.CreateShader(stage);
    gl.ShaderSource(shader, 1, &source, 0);
    gl.CompileShader(shader);
#if INTRO_LOG // the compiler's words; the compo exe learns of a failure from the link status
    int ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char info[4096];
        gl.GetShaderInfoLog(shader, sizeof info, 0, info);
        log_text("shader compile failed:\n");
        log_text(info);
        return 0;
    }
#endif
    gl.AttachShader(program, shader);
    return shader;
}

// Every program's link status is checked, the compo exe's too: a driver that refuses a shader
// (a GLSL version it lacks, a construct it rejects) links nothing, and a program name that
// links nothing draws black for 80 s. Zero tells the caller, who says so.
static unsigned link(unsigned program)
{
    gl.LinkProgram(program);
    int ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
#if INTRO_LOG
        char info[4096];
        gl.GetProgramInfoLog(program, sizeof info, 0, info);
        log_text("program link failed:\n");
        log_text(info);
#endif
        return 0;
    }
    return program;
}

unsigned gl_program(const char* vertex, const char* fragment)
{
#if INTRO_EDIT // build/intro-edit: the sources come from disk and reload (src/platform/edit)
    return edit_program(vertex, fragment);
#endif
    unsigned program = gl.CreateProgram();
    if (!compile_stage(program, GL_VERTEX_SHADER, vertex)) return 0;
    if (fragment && !compile_stage(program, GL_FRAGMENT_SHADER, fragment)) return 0;
    return link(program);
}

unsigned gl_compute_program(const char* compute)
{
    unsigned program = gl.CreateProgram();
    if (!compile_stage(program, GL_COMPUTE_SHADER, compute)) return 0;
    return link(program);
}

unsigned gl_texture_2d(GLenum internal_format, int width, int height, int levels, bool repeat)
{
    unsigned texture;
    gl.CreateTextures(GL_TEXTURE_2D, 1, &texture);
    gl.TextureStorage2D(texture, levels, internal_format, width, height);
    gl.TextureParameteri(texture, GL_TEXTURE_MIN_FILTER,
                         levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    gl.TextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    GLenum wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    gl.TextureParameteri(texture, GL_TEXTURE_WRAP_S, wrap);
    gl.TextureParameteri(texture, GL_TEXTURE_WRAP_T, wrap);
    return texture;
}

RenderTarget gl_render_target(GLenum color_format, int width, int height, bool with_depth)
{
    RenderTarget target = {0, 0, 0, width, height};
    gl.CreateFramebuffers(1, &target.framebuffer);
    target.color = gl_texture_2d(color_format, width, height, 1, false);
    gl.NamedFramebufferTexture(target.framebuffer, GL_COLOR_ATTACHMENT0, target.color, 0);
    if (with_depth) {
        target.depth = gl_texture_2d(GL_DEPTH_COMPONENT32F, width, height, 1, false);
        gl.NamedFramebufferTexture(target.framebuffer, GL_DEPTH_ATTACHMENT, target.depth, 0);
    }
    return target;
}

void gl_render_target_free(RenderTarget& target)
{
    gl.DeleteFramebuffers(1, &target.framebuffer);
    gl.DeleteTextures(1, &target.color);
    if (target.depth) gl.DeleteTextures(1, &target.depth);
    target.framebuffer = target.color = target.depth = 0;
}

void gl_read_rgb_top_down(int width, int height, unsigned char* rgb)
{
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    // Flip rows in place.
    int stride = width * 3;
    for (int y = 0; y < height / 2; ++y) {
        unsigned char* a = rgb + y * stride;
        unsigned char* b = rgb + (height - 1 - y) * stride;
        for (int i = 0; i < stride; ++i) {
            unsigned char t = a[i];
            a[i] = b[i];
            b[i] = t;
        }
    }
}

int gl_mip_count(int size)
{
    int levels = 1;
    while (size >>= 1) ++levels;
    return levels;
}

static void set_filtering(unsigned texture, int levels, GLenum wrap)
{
    gl.TextureParameteri(texture, GL_TEXTURE_MIN_FILTER,
                         levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    gl.TextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TextureParameteri(texture, GL_TEXTURE_WRAP_S, wrap);
    gl.TextureParameteri(texture, GL_TEXTURE_WRAP_T, wrap);
    gl.TextureParameteri(texture, GL_TEXTURE_WRAP_R, wrap);
}

unsigned gl_cube_map(GLenum internal_format, int size, int levels)
{
    unsigned texture;
    gl.CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &texture);
    gl.TextureStorage2D(texture, levels, internal_format, size, size);
    set_filtering(texture, levels, GL_CLAMP_TO_EDGE);
    return texture;
}

unsigned gl_texture_array(GLenum internal_format, int size, int layers)
{
    unsigned texture;
    int levels = gl_mip_count(size);
    gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texture);
    gl.TextureStorage3D(texture, levels, internal_format, size, size, layers);
    set_filtering(texture, levels, GL_REPEAT);
    return texture;
}
