// overloads.frag
#version 460
layout(location=0)out vec4 c;float a(float c,float d){return c*0.25+d*0.75;}vec2 a(vec2 c,vec2 d){return c*0.25+d*0.75;}vec3 a(vec3 c,vec3 d){return mix(c,d,0.75);}float b(int c){return float(c)*2.0;}float b(float c){return c*0.5;}void main(){float e=a(1.0,2.0);vec2 f=a(vec2(1.0),vec2(0.0,1.0));vec3 d=a(vec3(1.0,0.0,0.0),vec3(0.0,0.0,1.0));c=vec4(e+b(1)+b(2.0),f,d.x+d.z);}
