#version 460
layout(vertices=3)out;layout(location=0)in vec3 c[];layout(location=0)out vec3 b[];layout(location=0)uniform float a;void main(){b[gl_InvocationID]=c[gl_InvocationID];if(gl_InvocationID==0)gl_TessLevelInner[0]=a,gl_TessLevelOuter[0]=a,gl_TessLevelOuter[1]=a,gl_TessLevelOuter[2]=a;}
