#version 460
layout(std140, binding = 0) uniform Camera {
    mat4 view;
    mat4 projection;
    vec4 eye;
} camera;
layout(std140, binding = 1) uniform Frame {
    float time;
    mat4 joints[32];
};
layout(location = 0) in vec3 aPos;
layout(location = 1) in uvec3 aJoints;
layout(location = 2) in vec3 aWeights;
layout(location = 0) out vec3 vWorld;
out gl_PerVertex { vec4 gl_Position; };
void main()
{
    mat4 skin = joints[aJoints.x] * aWeights.x + joints[aJoints.y] * aWeights.y
              + joints[aJoints.z] * aWeights.z;
    vec4 w = skin * vec4(aPos, 1.0);
    w.y += sin(time) * 0.01;
    vWorld = w.xyz - camera.eye.xyz;
    gl_Position = camera.projection * camera.view * w;
}
