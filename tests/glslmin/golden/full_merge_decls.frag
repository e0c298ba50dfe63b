#version 460
layout(location=0)out vec4 a;uniform float u1,u2;void main(){float b=u1,c,d=b*1.5;vec2 e=vec2(u2);c=d+b;a=vec4(b,c,d,3)+vec4(e,e*2.5);}
