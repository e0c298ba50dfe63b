#version 460
layout(location = 0) flat in int mode;
layout(location = 0) out vec4 o;
void main()
{
    float acc = 0.0;
    int i = 0;
    while (i < 10) { acc += float(i); i++; if (acc > 20.0) break; }
    do { acc *= 0.5; --i; } while (i > 5);
    for (int j = 0, k = 3; j < k; j++) { if (j == 1) continue; acc += 1.0; }
    for (;;) { acc += 2.0; if (acc > 30.0) break; }
    switch (mode) {
    case 0: acc = 1.0; break;
    case 1:
    case 2: { acc = 2.0; break; }
    default: acc = -acc;
    }
    if (acc > 0.0) if (acc > 1.0) acc = 1.0; else acc = 0.5;
    o = vec4(acc);
}
