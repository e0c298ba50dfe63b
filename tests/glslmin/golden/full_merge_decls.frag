#version 460
layout(location=0)out vec4 c;uniform float u1,u2;const float a=1.5,b=2.5;void main(){float d=u1,e,f=d*a;vec2 g=vec2(u2),h=g*b;int i=1;const int j=2;e=f+d;c=vec4(d,e,f,float(i+j))+vec4(g,h);}
