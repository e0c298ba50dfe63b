#version 460
layout(location=0)out vec4 c;layout(location=1)uniform float k;void main(){vec3 a=vec3(1);vec2 b=vec2(0,1);vec4 d=vec4(0.5);mat2 m=mat2(1,0,0,1);mat3 n=mat3(2);ivec2 e=ivec2(3);vec4 f=vec4(-1);vec2 g=vec2(1,-1);float h=float(2.0);vec3 big=vec3(16777216.0,100000,1e5);c=vec4(a*n,1)+d+f+vec4(m*b,g)+vec4(float(e.x),h,big.x*k,big.y+big.z);}
