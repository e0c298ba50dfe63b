#version 460
// HDR to display: exposure, tone mapping, gamma.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_hdr;
layout(location = 0) uniform float u_exposure;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 hdr = texture(u_hdr, v_uv).rgb * u_exposure;
    // Reinhard, then the display's gamma 2.2.
    vec3 ldr = hdr / (1.0 + hdr);
    out_color = vec4(pow(ldr, vec3(1.0 / 2.2)), 1.0);
}
