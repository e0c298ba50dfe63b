#version 460 core
const float b=3.14159265;float a(float b){return clamp(b,0.,1.);}vec3 a(vec3 b){return clamp(b,vec3(0),vec3(1));}float d(float b){return b*b;}layout(location=0)in vec2 e;layout(location=0)out vec4 c;void main(){float f=a(length(e-vec2(.5))*2.);vec3 g=a(vec3(d(f),f,b*.1));c=vec4(g,1);}
