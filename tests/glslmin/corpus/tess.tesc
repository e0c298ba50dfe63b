#version 460
layout(vertices = 3) out;
layout(location = 0) in vec3 vPos[];
layout(location = 0) out vec3 tcPos[];
layout(location = 0) uniform float level;
void main()
{
    tcPos[gl_InvocationID] = vPos[gl_InvocationID];
    if (gl_InvocationID == 0) {
        gl_TessLevelInner[0] = level;
        gl_TessLevelOuter[0] = level;
        gl_TessLevelOuter[1] = level;
        gl_TessLevelOuter[2] = level;
    }
}
