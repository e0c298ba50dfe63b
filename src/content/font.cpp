#include "content/font.h"
#include <math.h>

namespace {

// The glyphs of CHARSET in order, '|' between them. A glyph is polylines of grid points, two
// digits each (x 0-4, y 0-6, y up), a space lifting the pen. Corners are cut by one unit.
const char CHARSET[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.:-/+,'%";
const char STROKES[] =
    "000516364540 0343|00063645443303 3342413000|4536160501103041|"
    "00063645413000|46060040 0333|460600 0333|45361605011030414323|"
    "0006 4046 0343|1636 2620 1030|464130100102|0006 031346 1340|060040|"
    "0006244640|00064046|100105163645413010|00063645443303|"
    "100105163645413010 2240|00063645443303 2340|453616050413334241301001|"
    "0646 2620|060110304146|0602204246|0600224046|0640 0046|062346 2320|"
    "06460040|100105163645413010 1234|152620 1030|05163645440040|"
    "05163645443313 334241301001|30360242|4606033342413000|"
    "4536160501103041423303|06464510|13040516364544331302011030414233|"
    "0110304145361605041343|1020 1121|1020 1121 1424 1525|1333|0046|0343 2125|2110|2625|"
    "0046 0505 4141";

// The strokes of `glyph` (from 1): a pointer to its first character.
const char* strokes_of(int glyph)
{
    const char* s = STROKES;
    for (int g = 1; g < glyph; ++g) {
        while (*s != '|') ++s;
        ++s;
    }
    return s;
}

float segment_distance(float px, float py, float ax, float ay, float bx, float by)
{
    float dx = bx - ax, dy = by - ay, qx = px - ax, qy = py - ay;
    float len2 = dx * dx + dy * dy;
    float t = len2 > 0 ? (qx * dx + qy * dy) / len2 : 0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    qx -= t * dx, qy -= t * dy;
    return sqrtf(qx * qx + qy * qy);
}

} // namespace

int font_glyph_count() { return int(sizeof CHARSET); } // the blank layer and each character

int font_glyph(char c)
{
    if (c >= 'a' && c <= 'z') c -= 'a' - 'A';
    for (int i = 0; CHARSET[i]; ++i)
        if (CHARSET[i] == c) return i + 1;
    return 0;
}

void font_glyph_distances(int glyph, int size, unsigned char* out)
{
    const char* strokes = glyph ? strokes_of(glyph) : "";
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // The texel's centre in glyph units.
            float px = (x + 0.5f) * FONT_LAYER_UNITS / size - 2;
            float py = (y + 0.5f) * FONT_LAYER_UNITS / size - 1;
            float d = FONT_RANGE;
            for (const char* s = strokes; *s && *s != '|';) {
                if (*s == ' ') {
                    ++s;
                    continue;
                }
                // One polyline: consecutive points are its segments (a lone point is a dot).
                float ax = s[0] - '0', ay = s[1] - '0';
                s += 2;
                float e = segment_distance(px, py, ax, ay, ax, ay);
                while (*s >= '0' && *s <= '9') {
                    float bx = s[0] - '0', by = s[1] - '0';
                    float f = segment_distance(px, py, ax, ay, bx, by);
                    e = f < e ? f : e;
                    ax = bx, ay = by;
                    s += 2;
                }
                d = e < d ? e : d;
            }
            out[y * size + x] = (unsigned char)(d / FONT_RANGE * 255 + 0.5f);
        }
}
