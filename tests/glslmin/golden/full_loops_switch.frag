#version 460
layout(location=0)flat in int a;layout(location=0)out vec4 b;void main(){float c=0.;int d=0;while(d<10){c+=float(d);d++;if(c>20.)break;}do c*=.5,--d;while(d>5);for(int e=0,f=3;e<f;e++){if(e==1)continue;c+=1.;}for(;;){c+=2.;if(c>30.)break;}switch(a){case 0:c=1.;break;case 1:case 2:c=2.;break;default:c=-c;}if(c>0.)if(c>1.)c=1.;else c=.5;b=vec4(c);}
