#version 460
// Final pass of a demo: exposure, a filmic curve (an uncharted-style rational fit with a
// white point), chromatic aberration at the borders, vignette, film grain and gamma.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_hdr;
layout(location = 0) uniform float u_exposure;
layout(location = 1) uniform float u_time;
layout(location = 2) uniform float u_fade;
layout(location = 0) out vec4 out_color;

const float SHOULDER = 0.22;
const float LINEAR_STRENGTH = 0.30;
const float LINEAR_ANGLE = 0.10;
const float TOE = 0.20;
const float TOE_NUMERATOR = 0.01;
const float TOE_DENOMINATOR = 0.30;
const float WHITE_POINT = 11.2;

vec3 filmic(vec3 x)
{
    return ((x * (SHOULDER * x + LINEAR_ANGLE * LINEAR_STRENGTH) + TOE * TOE_NUMERATOR) /
            (x * (SHOULDER * x + LINEAR_STRENGTH) + TOE * TOE_DENOMINATOR)) - TOE_NUMERATOR / TOE_DENOMINATOR;
}

float hash(vec2 p)
{
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

void main()
{
    vec2 centered = v_uv - 0.5;
    float radius = dot(centered, centered);
    vec2 shift = centered * radius * 0.01;
    vec3 hdr;
    hdr.r = texture(u_hdr, v_uv - shift).r;
    hdr.g = texture(u_hdr, v_uv).g;
    hdr.b = texture(u_hdr, v_uv + shift).b;
    vec3 exposed = hdr * u_exposure * 2.0;
    vec3 white_scale = vec3(1.0) / filmic(vec3(WHITE_POINT));
    vec3 mapped = filmic(exposed) * white_scale;
    float vignette = 1.0 - radius * 0.8;
    mapped *= vignette * vignette;
    float grain = (hash(v_uv * 1000.0 + fract(u_time)) - 0.5) * 0.03;
    mapped += vec3(grain);
    vec3 display = pow(clamp(mapped, 0.0, 1.0), vec3(1.0 / 2.2));
    out_color = vec4(display * u_fade, 1.0);
}
