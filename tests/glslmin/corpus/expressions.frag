#version 460
layout(location = 0) out vec4 o;
layout(location = 0) uniform float p;
layout(location = 1) uniform int n;
void main()
{
    float a = p, b = p * 2.0, c = p - 1.0;
    float r1 = (a + b) + c;       // parens redundant
    float r2 = a + (b + c);       // parens needed (float addition order)
    float r3 = a - (b - c);
    float r4 = (a * b) / (c * a);
    float r5 = -(-a);
    float r6 = a - -b;
    float r7 = (a > b) ? (a < c ? a : c) : (b = c, b);
    bool t = (a < b) && !(b < c) || (a == c) ^^ (b != c);
    int k = n;
    int m = (k << 2) >> 1 | (k & 3) ^ ~k % 5;
    int q = k++ + ++m - -k;
    a += b *= 2.0;
    o = vec4(r1 + r2 + r3 + r4, r5 + r6 + r7, float(t), float(m + q)) * a;
}
