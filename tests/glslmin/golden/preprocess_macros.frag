#version 460
layout(location=0)in vec2 vUv;layout(location=0)out vec4 o;float fog(float d){return exp(-(d*0.1*(d*0.1)));}void main(){float s=0.0;for(int i=0;i<4;i++)s+=0.0+(1.0-0.0)*(float(i)/float(4));s*=fog(length(vUv));s+=vUv.x*vUv.x;s+=0.25;o=vec4(s);}
