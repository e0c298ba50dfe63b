#version 460
layout(location=0)in vec3 a;layout(location=1)in vec2 c;layout(location=0)out vec2 d;layout(location=1)out vec3 e;out float unlocatedVarying;layout(location=0)uniform mat4 b;void main(){d=c;e=a;unlocatedVarying=a.z;gl_Position=b*vec4(a,1);}
