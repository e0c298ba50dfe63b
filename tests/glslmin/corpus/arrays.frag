#version 460
layout(location = 0) out vec4 o;
const float weights[5] = float[5](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);
const vec2 offsets[] = vec2[](vec2(1.0, 0.0), vec2(0.0, 1.0));
float table[3];
void main()
{
    float[4] local = float[4](1.0, 2.0, 3.0, 4.0);
    int idx[2] = int[2](0, 1);
    table[0] = 1.0; table[1] = 2.0; table[2] = 3.0;
    float s = 0.0;
    for (int i = 0; i < weights.length(); ++i)
        s += weights[i] * local[i % local.length()] * table[i % 3];
    o = vec4(s, offsets[idx[1]], float(offsets.length()));
}
