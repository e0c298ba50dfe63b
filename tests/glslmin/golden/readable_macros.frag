#version 460
#define SAMPLES 4
#define SQ(x)((x)*(x))
#define LERP(a,b,t)((a)+((b)-(a))*(t))
#define CAT(a,b)a##b
#define USE_FOG 1
layout(location=0)in vec2 vUv;
layout(location=0)out vec4 o;
float CAT(fo,g)(float d){return exp(-SQ(d*0.1));}
void main()
{
float s=0.0;
for(int i=0;i<SAMPLES;i++)
s+=LERP(0.0,1.0,float(i)/float(SAMPLES));
#if USE_FOG&&SAMPLES>2
s*=fog(length(vUv));
#else
s=0.0;
#endif
#ifdef UNDEFINED_THING
s=-1.0;
#elif defined(SQ)
s+=SQ(vUv.x);
#endif
#undef SQ
#ifndef SQ
s+=0.25;
#endif
o=vec4(s);
}
