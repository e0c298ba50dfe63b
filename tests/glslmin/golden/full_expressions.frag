#version 460
layout(location=0)out vec4 c;layout(location=0)uniform float a;layout(location=1)uniform int b;void main(){float d=a,e=a*2.,f=a-1.,i=d+e+f,j=d+(e+f),k=d-(e-f),l=d*e/(f*d),m=- -d,n=d- -e,o=d>e?d<f?d:f:(e=f,e);bool p=d<e&&!(e<f)||d==f^^e!=f;int g=b,h=g<<2>>1|g&3^~g%5,q=g+++ ++h- -g;d+=e*=2.;c=vec4(i+j+k+l,m+n+o,float(p),float(h+q))*d;}
