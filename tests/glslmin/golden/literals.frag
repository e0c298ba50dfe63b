#version 460
layout(location=0)out vec4 o;void main(){float a=1.+.5+1e5+.001+1.+.0025+1e-6+123.456;double d=1.lf+.5lf+1e6lf;int i=16+8+0+1000;uint u=4294967295u+16u+16u;int s=2147483647;float e=15e9+3.+.25;o=vec4(a,float(d),float(i)+float(u)+float(s),e);}
