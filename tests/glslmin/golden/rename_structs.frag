// structs.frag
#version 460
struct a{vec3 a;float c;float b;};struct b{vec3 f;vec3 d;float e;};layout(location=0)in vec3 f;layout(location=0)out vec4 c;a d(vec3 f){a c;c.a=f;c.c=0.5;c.b=0.0;return c;}vec3 e(a c,b g){vec3 h=g.f-f;float i=g.e/max(dot(h,h),0.0001);return c.a*g.d*i*(1.0-c.b)*(1.0-c.c*0.5);}void main(){b f=b(vec3(1.0,2.0,3.0),vec3(1.0,1.0,1.0),10.0);a g=d(vec3(0.8,0.1,0.1));c=vec4(e(g,f),1.0);}
