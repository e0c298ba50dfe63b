#version 460
layout(location=0)out vec4 a;float b(float a){return a*3.;}void main(){float c=2.;c+=5.;c+=6.;for(int d=0;d<2;d++)c+=float(d);a=vec4(b(c),2,0,1);}
