#version 460
layout(location=0)in vec2 b;layout(location=1)in vec3 c;in float unlocatedVarying;layout(location=0)out vec4 a;void main(){a=vec4(b,c.x+unlocatedVarying,1);}
