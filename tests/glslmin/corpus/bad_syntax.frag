#version 460
layout(location = 0) out vec4 o;
void main()
{
    float a = 1.0 +;
    o = vec4(a);
}
