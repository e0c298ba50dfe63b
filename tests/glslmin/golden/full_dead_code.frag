#version 460
layout(location=0)out vec4 b;layout(location=3)uniform float e;layout(binding=2)uniform sampler2D keptByBinding;float a=0.;float c(){a+=1.;return a;}float d(float a){return a*.5;}void main(){float e=1.,f=c();b=vec4(d(e),a,0,1);}
