#version 460
layout(location=0)out vec4 d;const float c[5]=float[5](.227027,.1945946,.1216216,.054054,.016216);const vec2 b[]=vec2[](vec2(1,0),vec2(0,1));float a[3];void main(){float[4]f=float[4](1.,2.,3.,4.);int h[2]=int[2](0,1);a[0]=1.;a[1]=2.;a[2]=3.;float g=0.;for(int e=0;e<c.length();++e)g+=c[e]*f[e%f.length()]*a[e%3];d=vec4(g,b[h[1]],float(b.length()));}
