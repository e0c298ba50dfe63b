#version 460 core
const float PI=3.14159265;float saturate(float x){return clamp(x,0.0,1.0);}vec3 saturate(vec3 x){return clamp(x,vec3(0.0),vec3(1.0));}float sq(float v){return v*v;}layout(location=0)in vec2 vUv;layout(location=0)out vec4 fragColor;void main(){float d=saturate(length(vUv-vec2(0.5,0.5))*2.0);vec3 c=saturate(vec3(sq(d),d,PI*0.1));fragColor=vec4(c,1.0);}
