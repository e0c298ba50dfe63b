#version 460
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 o;
struct S { vec4 xyzw; float rgb; float w; };
void main()
{
    vec4 v = vColor.wzyx;
    v.xy = v.yx * 2.0;
    v.rgb += vColor.bgr;
    vec2 st = v.st + v.pq;
    S s = S(v, 1.0, 2.0);
    s.xyzw.x = s.rgb + s.w;
    o = vec4(st, s.xyzw.zw) + v.xxxx + vec4(vColor.x).yyyy;
}
