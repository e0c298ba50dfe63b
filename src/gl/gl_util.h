// Small GL helpers the render stages share.
#pragma once
#include "gl/gl_api.h"

// Compiles and links a program from one source per stage (0 to skip a stage). Returns 0 on
// failure (a stage that did not compile or a program that did not link), after logging the
// driver's info log where INTRO_LOG is on.
unsigned gl_program(const char* vertex, const char* fragment);
unsigned gl_compute_program(const char* compute);

// An immutable 2D texture (`levels` mips), linear filtering, clamped or repeating.
unsigned gl_texture_2d(GLenum internal_format, int width, int height, int levels, bool repeat);

// An immutable cube map (`levels` mips, trilinear, seamless filtering enabled by the caller).
unsigned gl_cube_map(GLenum internal_format, int size, int levels);
// An immutable 2D array texture with a full mip chain, repeating, trilinear.
unsigned gl_texture_array(GLenum internal_format, int size, int layers);
// Number of mips of a full chain for a `size` texel side.
int gl_mip_count(int size);

// A framebuffer object with one colour texture (and optionally a depth texture).
struct RenderTarget {
    unsigned framebuffer, color, depth;
    int width, height;
};
RenderTarget gl_render_target(GLenum color_format, int width, int height, bool with_depth);
void gl_render_target_free(RenderTarget& target);

// Reads the bound read framebuffer's `width` x `height` RGB8 pixels, rows top-down as image
// files store them (GL's rows run bottom-up).
void gl_read_rgb_top_down(int width, int height, unsigned char* rgb);
