#version 460
layout(local_size_x = 64) in;
struct Particle { vec4 position; vec4 velocity; };
layout(std430, binding = 0) buffer Particles { Particle particles[]; };
layout(location = 0) uniform float dt;
vec3 gravity() { return vec3(0.0, -9.81, 0.0); }
void integrate(inout Particle p, float h)
{
    p.velocity.xyz += gravity() * h;
    p.position.xyz += p.velocity.xyz * h;
    if (p.position.y < 0.0) { p.position.y = -p.position.y; p.velocity.y *= -0.5; }
}
void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(particles.length())) return;
    Particle p = particles[i];
    integrate(p, dt);
    particles[i] = p;
}
