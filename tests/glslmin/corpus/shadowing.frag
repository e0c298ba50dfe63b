#version 460
layout(location = 0) out vec4 outColor;
float value = 2.0;          // global, shadowed below
float scale(float value)    // parameter shadows the global
{
    return value * 3.0;
}
void main()
{
    float r = value;        // the global
    {
        float value = 5.0;  // inner block shadows the global
        r += value;
        {
            float value = value + 1.0; // initializer sees the outer one
            r += value;
        }
    }
    for (int value = 0; value < 2; value++)
        r += float(value);
    outColor = vec4(scale(r), value, 0.0, 1.0);
}
