#version 460
layout(location=0)out vec4 b;void a(inout float b,in float d,out float e){e=b;b+=d;}void c(vec2 b,out float d,out float e){d=b.x;e=b.y;}void main(){float d=0.,e;a(d,2.,e);a(d,3.,e);float f,g;c(vec2(4,5),f,g);b=vec4(d,e,f,g);}
