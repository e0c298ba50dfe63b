#version 460
#include "layout.glsl"
// A line of text: the glyph of this cell (monospaced: one every LAYOUT_FONT_ADVANCE units) from
// its distance layer, the stroke drawn at the style's weight with a dark shadow around it so it
// reads over a bright wall. The shadow ends 1 unit from the stroke's centre: at the cell's and
// the quad's edges (1 unit from any stroke) nothing is drawn, so no seam. Premultiplied alpha.
layout(location = VARY_OVERLAY_LOCAL) in vec2 v_local;
layout(binding = TEX_OVERLAY_FONT) uniform sampler2DArray u_font;
layout(location = U_OVERLAY_STYLE) uniform vec4 u_style;
layout(location = U_OVERLAY_COLOR) uniform vec4 u_color;
layout(location = U_OVERLAY_TEXT) uniform vec4 u_text[LAYOUT_OVERLAY_TEXT_VEC4];
layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    float cell = floor((v_local.x + 1.0) / float(LAYOUT_FONT_ADVANCE));
    int n = int(cell);
    vec2 p = vec2(v_local.x - cell * float(LAYOUT_FONT_ADVANCE) + 2.0, v_local.y + 1.0);
    float d = texture(u_font, vec3(p / float(LAYOUT_FONT_UNITS), u_text[n >> 2][n & 3])).r *
              LAYOUT_FONT_RANGE;
    float ink = clamp((u_style.x - d) / u_style.w + 0.5, 0.0, 1.0);
    float shadow = u_style.y * clamp((1.0 - d) / (1.0 - u_style.x), 0.0, 1.0);
    float a = (ink + (1.0 - ink) * shadow) * u_style.z;
    out_color = vec4(u_color.rgb * ink * u_style.z, a);
}
