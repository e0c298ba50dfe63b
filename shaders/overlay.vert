#version 460
#include "layout.glsl"
// A quad (a triangle strip of 4 vertices, no vertex buffer) over a rectangle given in local
// units: glyph units for a line of text, the box's 0..1 for the robot's view frame.
layout(location = U_OVERLAY_RECT) uniform vec4 u_rect;
layout(location = U_OVERLAY_EXTENT) uniform vec4 u_extent;
layout(location = VARY_OVERLAY_LOCAL) out vec2 v_local;

void main()
{
    v_local = mix(u_extent.xy, u_extent.zw, vec2(gl_VertexID & 1, gl_VertexID >> 1));
    gl_Position = vec4(u_rect.xy + v_local * u_rect.zw, 0.0, 1.0);
}
