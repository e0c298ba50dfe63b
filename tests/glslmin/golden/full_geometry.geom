#version 460
layout(triangles)in;layout(triangle_strip,max_vertices=3)out;layout(location=0)in vec3 b[];layout(location=0)out vec3 a;void main(){for(int c=0;c<3;++c){a=normalize(b[c]);gl_Position=gl_in[c].gl_Position;EmitVertex();}EndPrimitive();}
