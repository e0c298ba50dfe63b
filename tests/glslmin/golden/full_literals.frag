#version 460
layout(location=0)out vec4 a;void main(){a=vec4(100001.5+.001+1.+.0025+1e-6+123.456,float(1.lf+.5lf+1e6lf),1024.+float(4294967295u+16u+16u)+float(2147483647),15e9+3.+.25);}
