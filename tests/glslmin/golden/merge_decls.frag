#version 460
layout(location=0)out vec4 o;uniform float u1,u2;const float K1=1.5,K2=2.5;void main(){float a=u1,b,c=a*K1;vec2 v=vec2(u2),w=v*K2;int i=1;const int j=2;b=c+a;o=vec4(a,b,c,float(i+j))+vec4(v,w);}
