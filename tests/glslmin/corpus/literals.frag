#version 460
layout(location = 0) out vec4 o;
void main()
{
    float a = 1.0 + 0.50 + 100000.0 + 0.001 + 1.0f + 2.5e-3 + 0.000001 + 123.456;
    double d = 1.0lf + 0.5LF + 1000000.0lf;
    int i = 0x10 + 010 + 0 + 1000;
    uint u = 0xFFFFFFFFu + 16u + 0x10U;
    int s = 0x7fffffff;
    float e = 1.5E+10 + 3.0e0 + 00.250;
    o = vec4(a, float(d), float(i) + float(u) + float(s), e);
}
