#include "render/overlay_pass.h"
#include "content/font.h"
#include "gl/gl_util.h"
#include "layout.glsl"
#include "shaders.h"

static_assert(OVERLAY_TEXT_CHARS == LAYOUT_OVERLAY_TEXT_VEC4 * 4, "u_text holds a line");

namespace {

unsigned text_program, screen_program, font, vertex_array;
// Texels per glyph layer side: 8 per glyph unit, so a stroke's edge stays sharp up to a cap
// height of about 48 pixels (the title at 1080p is larger: its edge is then bilinear, still
// smooth since distances interpolate).
const int FONT_TEXELS = 64;

// Per OverlayStyle: stroke half width (glyph units), shadow, colour.
const float STYLES[3][5] = {
    {0.62f, 0.65f, 1.0f, 0.93f, 0.82f},  // title: heavy, warm white
    {0.46f, 0.55f, 0.95f, 0.92f, 0.86f}, // card
    {0.40f, 0.45f, 0.55f, 1.0f, 0.85f},  // the robot's view: its cyan
};

void uniform4(int location, float x, float y, float z, float w)
{
    const float v[4] = {x, y, z, w};
    gl.Uniform4fv(location, 1, v);
}

void quad(float x, float y, float unit_x, float unit_y, float x0, float y0, float x1, float y1)
{
    uniform4(U_OVERLAY_RECT, x, y, unit_x, unit_y);
    uniform4(U_OVERLAY_EXTENT, x0, y0, x1, y1);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

} // namespace

bool overlay_pass_init()
{
    text_program = gl_program(shader_overlay_vert, shader_overlay_text_frag);
    screen_program = gl_program(shader_overlay_vert, shader_overlay_frag);
    gl.CreateVertexArrays(1, &vertex_array);
    int layers = font_glyph_count();
    font = gl_texture_array(GL_R8, FONT_TEXELS, layers);
    unsigned char* texels = new unsigned char[FONT_TEXELS * FONT_TEXELS];
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int g = 0; g < layers; ++g) {
        font_glyph_distances(g, FONT_TEXELS, texels);
        gl.TextureSubImage3D(font, 0, 0, 0, g, FONT_TEXELS, FONT_TEXELS, 1, GL_RED,
                             GL_UNSIGNED_BYTE, texels);
    }
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.GenerateTextureMipmap(font);
    delete[] texels;
    return text_program && screen_program;
}

void overlay_pass(const World&, const FrameInputs& frame, FrameTargets& targets)
{
    if (!frame.text_count && frame.hud <= 0 && frame.flash <= 0 && frame.fade <= 0) return;
    const Viewport& box = targets.box;
    gl.BindFramebuffer(GL_FRAMEBUFFER, targets.output);
    gl.Viewport(box.x, box.y, box.width, box.height);
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied
    gl.BindVertexArray(vertex_array);
    gl.UseProgram(text_program);
    gl.BindTextureUnit(TEX_OVERLAY_FONT, font);
    for (int i = 0; i < frame.text_count; ++i) {
        const OverlayText& t = frame.text[i];
        if (t.alpha <= 0 || t.length <= 0) continue;
        const float* style = STYLES[t.style];
        // Glyph units in NDC: the cap height is FONT_HEIGHT units; square in pixels.
        float unit_y = 2 * t.height / FONT_HEIGHT;
        float unit_x = unit_y * box.height / box.width;
        float per_pixel = FONT_HEIGHT / (t.height * box.height);
        uniform4(U_OVERLAY_STYLE, style[0], style[1], t.alpha, per_pixel);
        uniform4(U_OVERLAY_COLOR, style[2], style[3], style[4], 1);
        float codes[OVERLAY_TEXT_CHARS] = {};
        int n = t.length < OVERLAY_TEXT_CHARS ? t.length : OVERLAY_TEXT_CHARS;
        for (int c = 0; c < n; ++c) codes[c] = float(font_glyph(t.chars[c]));
        gl.Uniform4fv(U_OVERLAY_TEXT, LAYOUT_OVERLAY_TEXT_VEC4, codes);
        quad(2 * t.x - 1, 2 * t.y - 1, unit_x, unit_y, -1, -1, float(FONT_ADVANCE * n - 1),
             float(FONT_LAYER_UNITS - 1));
    }
    if (frame.hud > 0 || frame.flash > 0 || frame.fade > 0) {
        gl.UseProgram(screen_program);
        uniform4(U_OVERLAY_SCREEN, frame.hud, frame.hud_scan, frame.flash, frame.fade);
        gl.Uniform2f(U_OVERLAY_PIXELS, float(box.width), float(box.height));
        quad(-1, -1, 2, 2, 0, 0, 1, 1);
    }
    gl.Disable(GL_BLEND);
}
