#version 460
layout(location=0)out vec4 a;void main(){float b=1.+.5+1e5+.001+1.+.0025+1e-6+123.456;double c=1.lf+.5lf+1e6lf;int d=16+8+0+1000;uint e=4294967295u+16u+16u;int f=2147483647;float g=15e9+3.+.25;a=vec4(b,float(c),float(d)+float(e)+float(f),g);}
