#version 460
#include "layout.glsl"
// Over the whole box: the robot's view (a thin frame with corner brackets, a scan line sweeping
// down once a bar, faint raster lines, a crosshair, darker edges), then the flash and the fade,
// composed so that the fade covers everything drawn before it. Premultiplied alpha.
layout(location = VARY_OVERLAY_LOCAL) in vec2 v_local;
layout(location = U_OVERLAY_SCREEN) uniform vec4 u_screen;
layout(location = U_OVERLAY_PIXELS) uniform vec2 u_pixels;
layout(location = FRAG_COLOR) out vec4 out_color;

// Coverage of a line `width` pixels wide at distance `d` pixels from its centre.
float line(float d, float width)
{
    return clamp(0.5 * width + 0.5 - abs(d), 0.0, 1.0);
}

void main()
{
    vec2 px = v_local * u_pixels;
    float unit = max(u_pixels.y / 360.0, 1.0); // line widths scale with the box
    float hud = u_screen.x;
    float a = 0.0;
    if (hud > 0.0) {
        vec2 inset = vec2(0.045 * u_pixels.y);
        vec2 q = min(px - inset, u_pixels - inset - px); // >= 0 inside the frame
        float inside = step(0.0, min(q.x, q.y) + unit);
        // The thin frame, and brackets at the corners that grow in as the view boots.
        float frame = max(line(q.x, unit), line(q.y, unit)) * inside;
        float reach = hud * 0.12 * u_pixels.y;
        float corner = step(min(q.x, q.y), 3.0 * unit) * step(max(q.x, q.y), reach);
        float bracket = max(line(q.x, 2.0 * unit), line(q.y, 2.0 * unit)) * corner * inside;
        // The scan line and its fading trail above it.
        float dy = px.y - u_screen.y * u_pixels.y;
        float scan = line(dy, unit) + 0.25 * exp(-dy / (0.08 * u_pixels.y)) * step(0.0, dy);
        float raster = 0.06 * step(mod(px.y, 3.0 * unit), unit);
        // The crosshair: four short arms around a gap.
        vec2 c = abs(px - 0.5 * u_pixels);
        float arm = 0.035 * u_pixels.y, gap = 0.012 * u_pixels.y;
        float cross = max(line(c.y, unit) * step(gap, c.x) * step(c.x, arm),
                          line(c.x, unit) * step(gap, c.y) * step(c.y, arm));
        a = clamp(0.35 * frame + 0.9 * bracket + 0.5 * scan + raster + 0.6 * cross, 0.0, 1.0) * hud;
    }
    vec2 e = v_local * 2.0 - 1.0;
    float vignette = 0.35 * hud * clamp(dot(e, e) * 0.5 - 0.15, 0.0, 1.0);
    float flash = u_screen.z, fade = u_screen.w;
    vec3 colour = vec3(0.55, 1.0, 0.85) * a + flash;
    out_color = vec4(colour * (1.0 - fade), 1.0 - (1.0 - a) * (1.0 - vignette) * (1.0 - fade));
}
