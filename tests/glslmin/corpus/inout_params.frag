#version 460
layout(location = 0) out vec4 o;
void accumulate(inout float total, in float v, out float previous)
{
    previous = total;
    total += v;
}
void split(vec2 p, out float x, out float y) { x = p.x; y = p.y; }
void main()
{
    float t = 0.0;
    float prev;
    accumulate(t, 2.0, prev);
    accumulate(t, 3.0, prev);
    float a, b;
    split(vec2(4.0, 5.0), a, b);
    o = vec4(t, prev, a, b);
}
