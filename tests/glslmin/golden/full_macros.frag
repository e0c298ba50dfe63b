#version 460
layout(location=0)in vec2 a;layout(location=0)out vec4 c;float b(float a){return exp(-(a*.1*(a*.1)));}void main(){float d=0.;for(int e=0;e<4;e++)d+=0.+(1.-0.)*(float(e)/4.);d*=b(length(a));d+=a.x*a.x;d+=.25;c=vec4(d);}
