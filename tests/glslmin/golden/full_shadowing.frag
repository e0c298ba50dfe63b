#version 460
layout(location=0)out vec4 b;float a=2.;float c(float a){return a*3.;}void main(){float d=a;{float f=5.;d+=f;{float g=f+1.;d+=g;}}for(int e=0;e<2;e++)d+=float(e);b=vec4(c(d),a,0,1);}
