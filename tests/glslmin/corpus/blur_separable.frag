#version 460
// Separable Gaussian blur, one direction per pass; nine taps folded into five bilinear
// fetches with the weights and offsets of the discrete kernel.
layout(location = 0) in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform vec2 u_direction;   // texel size along the blur axis
layout(location = 0) out vec4 out_color;

const float WEIGHT_0 = 0.2270270270;
const float WEIGHT_1 = 0.3162162162;
const float WEIGHT_2 = 0.0702702703;
const float OFFSET_1 = 1.3846153846;
const float OFFSET_2 = 3.2307692308;

void main()
{
    vec3 sum = texture(u_source, v_uv).rgb * WEIGHT_0;
    sum += texture(u_source, v_uv + u_direction * OFFSET_1).rgb * WEIGHT_1;
    sum += texture(u_source, v_uv - u_direction * OFFSET_1).rgb * WEIGHT_1;
    sum += texture(u_source, v_uv + u_direction * OFFSET_2).rgb * WEIGHT_2;
    sum += texture(u_source, v_uv - u_direction * OFFSET_2).rgb * WEIGHT_2;
    out_color = vec4(sum, 1.0);
}
