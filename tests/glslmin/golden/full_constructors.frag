#version 460
layout(location=0)out vec4 a;layout(location=1)uniform float b;void main(){vec3 d=vec3(1);vec2 e=vec2(0,1);vec4 f=vec4(.5);mat2 g=mat2(1,0,0,1);mat3 h=mat3(2);ivec2 i=ivec2(3);vec4 j=vec4(-1);vec2 k=vec2(1,-1);float l=float(2.);vec3 c=vec3(16777216.,1e5,1e5);a=vec4(d*h,1)+f+j+vec4(g*e,k)+vec4(float(i.x),l,c.x*b,c.y+c.z);}
