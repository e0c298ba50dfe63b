#version 460
float c(float b){return b*b;}float a(float b){return clamp(b,0.,1.);}vec3 a(vec3 b){return clamp(b,vec3(0),vec3(1));}layout(location=0)out vec4 b;void main(){b=vec4(c(2.),a(.5),0,1);}
