// shadowing.frag
#version 460
layout(location=0)out vec4 b;float a=2.0;float c(float a){return a*3.0;}void main(){float d=a;{float f=5.0;d+=f;{float g=f+1.0;d+=g;}}for(int e=0;e<2;e++)d+=float(e);b=vec4(c(d),a,0.0,1.0);}
