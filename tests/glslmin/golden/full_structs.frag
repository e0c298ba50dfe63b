#version 460
struct a{vec3 a;float c;float b;};struct b{vec3 f;vec3 d;float e;};layout(location=0)in vec3 f;layout(location=0)out vec4 c;a d(vec3 f){a c;c.a=f;c.c=.5;c.b=0.;return c;}vec3 e(a c,b g){vec3 h=g.f-f;return c.a*g.d*(g.e/max(dot(h,h),1e-4))*(1.-c.b)*(1.-c.c*.5);}void main(){b f=b(vec3(1,2,3),vec3(1),10.);a g=d(vec3(.8,.1,.1));c=vec4(e(g,f),1);}
