#version 460
layout(location=0)in vec4 a;layout(location=0)out vec4 c;struct b{vec4 xyzw;float rgb;float w;};void main(){vec4 d=a.wzyx;d.xy=d.yx*2.;d.rgb+=a.bgr;b e=b(d,1.,2.);e.xyzw.x=e.rgb+e.w;c=vec4(d.st+d.pq,e.xyzw.zw)+d.xxxx+vec4(a.x).yyyy;}
