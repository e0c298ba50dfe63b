#version 460
// Particle system step: curl-like swirl around the axis, gravity, drag, respawn at the
// emitter when a particle dies, written back in place.
layout(local_size_x = 128) in;
struct Particle {
    vec4 position;   // xyz, w = age in seconds
    vec4 velocity;   // xyz, w = lifetime
};
layout(std430, binding = 0) buffer Particles { Particle particles[]; };
layout(location = 0) uniform float u_dt;
layout(location = 1) uniform float u_time;
layout(location = 2) uniform uint u_count;

const vec3 GRAVITY = vec3(0.0, -2.5, 0.0);
const float DRAG = 0.35;
const float SWIRL = 1.7;

float random(uint seed)
{
    seed = (seed ^ 61u) ^ (seed >> 16u);
    seed *= 9u;
    seed = seed ^ (seed >> 4u);
    seed *= 0x27d4eb2du;
    seed = seed ^ (seed >> 15u);
    return float(seed) / 4294967295.0;
}

void main()
{
    uint index = gl_GlobalInvocationID.x;
    if (index >= u_count)
        return;
    Particle p = particles[index];
    float age = p.position.w + u_dt;
    if (age > p.velocity.w) {
        float angle = random(index * 3u + uint(u_time * 60.0)) * 6.2831853;
        float speed = 2.0 + random(index * 3u + 1u) * 1.5;
        p.position = vec4(0.0, 0.2, 0.0, 0.0);
        p.velocity = vec4(cos(angle) * 0.6, speed, sin(angle) * 0.6, 2.0 + random(index * 3u + 2u) * 2.0);
        age = 0.0;
    }
    vec3 swirl = SWIRL * vec3(-p.position.z, 0.0, p.position.x);
    vec3 acceleration = GRAVITY + swirl - DRAG * p.velocity.xyz;
    p.velocity.xyz += acceleration * u_dt;
    p.position.xyz += p.velocity.xyz * u_dt;
    p.position.w = age;
    particles[index] = p;
}
