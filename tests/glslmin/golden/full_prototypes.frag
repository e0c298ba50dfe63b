#version 460
layout(location=0)out vec4 c;float a(float,vec2);float b(float c[2]);void main(){float d[2]=float[2](1.,2.);c=vec4(a(1.,vec2(0,1)),b(d),0,1);}float a(float c,vec2 d){return c*d.y;}float b(float c[2]){return c[0]+c[1];}
