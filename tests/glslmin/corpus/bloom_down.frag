#version 460
// Bloom, first pass: a bright-pass filter and a 2x downsample in one. Four bilinear taps at
// the corners of the destination texel average 16 source texels; a soft knee keeps the
// threshold from popping.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform vec2 u_source_texel;  // 1 / source size
layout(location = 1) uniform float u_threshold;
layout(location = 2) uniform float u_knee;
layout(location = 0) out vec4 out_color;

float luminance(vec3 c)
{
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

vec3 bright_pass(vec3 c)
{
    float brightness = max(c.r, max(c.g, c.b));
    float soft = brightness - u_threshold + u_knee;
    soft = clamp(soft, 0.0, 2.0 * u_knee);
    soft = soft * soft / (4.0 * u_knee + 0.00001);
    float contribution = max(soft, brightness - u_threshold) / max(brightness, 0.00001);
    return c * contribution;
}

void main()
{
    vec2 offset = u_source_texel;
    vec3 a = texture(u_source, v_uv + vec2(-offset.x, -offset.y)).rgb;
    vec3 b = texture(u_source, v_uv + vec2(offset.x, -offset.y)).rgb;
    vec3 c = texture(u_source, v_uv + vec2(-offset.x, offset.y)).rgb;
    vec3 d = texture(u_source, v_uv + vec2(offset.x, offset.y)).rgb;
    // Karis average: weight each tap by 1 / (1 + luma) so single hot pixels do not flicker
    float wa = 1.0 / (1.0 + luminance(a));
    float wb = 1.0 / (1.0 + luminance(b));
    float wc = 1.0 / (1.0 + luminance(c));
    float wd = 1.0 / (1.0 + luminance(d));
    vec3 sum = a * wa + b * wb + c * wc + d * wd;
    vec3 average = sum / (wa + wb + wc + wd);
    out_color = vec4(bright_pass(average), 1.0);
}
