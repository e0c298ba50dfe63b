#version 460
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
layout(location = 0) out vec2 uvCoord;      // renamed, same name as the .frag input
layout(location = 1) out vec3 worldPosition;
out float unlocatedVarying;                  // no location: kept as is
layout(location = 0) uniform mat4 mvp;
void main()
{
    uvCoord = texcoord;
    worldPosition = position;
    unlocatedVarying = position.z;
    gl_Position = mvp * vec4(position, 1.0);
}
