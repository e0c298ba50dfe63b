// The intro's font: vector strokes on a 4 x 6 grid (straight lines, chamfered corners, like
// stencilled plate lettering), no font file and no GDI: the exe and the headless runner draw the
// same letters. At precalc each glyph becomes a layer of distances to its strokes; the overlay
// pass draws text from them at any size, the stroke's weight chosen when drawing.
#pragma once
#include "layout.glsl"

// Glyph space: x 0..FONT_WIDTH, y 0..FONT_HEIGHT (the cap height, y up), one glyph every
// FONT_ADVANCE units. A layer covers x in [-2, 6], y in [-1, 7]: FONT_LAYER_UNITS square.
// (shaders/layout.glsl holds the measures the overlay's shader shares.)
const int FONT_WIDTH = 4, FONT_HEIGHT = 6, FONT_ADVANCE = LAYOUT_FONT_ADVANCE;
const int FONT_LAYER_UNITS = LAYOUT_FONT_UNITS;
// Distances are stored as bytes: 255 = FONT_RANGE units or more from a stroke.
const float FONT_RANGE = LAYOUT_FONT_RANGE;

// Glyphs: layer 0 is blank (space and anything the font lacks); lower case draws as upper case.
int font_glyph_count();
int font_glyph(char c);
// The distance layer of `glyph`: size x size bytes, row 0 at y = -1 (the bottom).
void font_glyph_distances(int glyph, int size, unsigned char* out);
