#version 460
layout(location=0)out vec4 a;layout(location=1)uniform float b;void main(){vec3 c=vec3(16777216.,1e5,1e5);a=vec4(vec3(1)*mat3(2),1)+vec4(.5)+vec4(-1)+vec4(mat2(1,0,0,1)*vec2(0,1),vec2(1,-1))+vec4(float(ivec2(3).x),2,c.x*b,c.y+c.z);}
