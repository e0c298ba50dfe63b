#version 460
layout(location = 0) in vec2 uvCoord;
layout(location = 1) in vec3 worldPosition;
in float unlocatedVarying;
layout(location = 0) out vec4 fragColor;
void main()
{
    fragColor = vec4(uvCoord, worldPosition.x + unlocatedVarying, 1.0);
}
