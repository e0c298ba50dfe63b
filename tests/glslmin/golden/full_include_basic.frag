#version 460 core
float a(float b){return clamp(b,0.,1.);}vec3 a(vec3 b){return clamp(b,vec3(0),vec3(1));}float c(float b){return b*b;}layout(location=0)in vec2 d;layout(location=0)out vec4 b;void main(){float e=a(length(d-vec2(.5))*2.);vec3 f=a(vec3(c(e),e,3.1415927*.1));b=vec4(f,1);}
