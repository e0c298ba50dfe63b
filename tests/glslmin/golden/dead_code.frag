#version 460
layout(location=0)out vec4 o;layout(location=3)uniform float keptByLocation;layout(binding=2)uniform sampler2D keptByBinding;float counter=0.0;float sideEffect(){counter+=1.0;return counter;}float used(float x){return x*0.5;}void main(){float a=1.0;float d=sideEffect();o=vec4(used(a),counter,0.0,1.0);}
