#version 460
layout(location=0)out vec4 o;float helper(float,vec2);float other(float weights[2]);void main(){float w[2]=float[2](1.0,2.0);o=vec4(helper(1.0,vec2(0.0,1.0)),other(w),0.0,1.0);}float helper(float value,vec2 direction){return value*direction.y;}float other(float weights[2]){return weights[0]+weights[1];}
