#version 460
// A small sphere-traced scene of the kind a 4k or 64k intro opens with: a rounded box on a
// plane with a twisted column, soft shadows, ambient occlusion and distance fog.
layout(location = 0) in vec2 v_uv;
layout(location = 0) uniform float u_time;
layout(location = 1) uniform vec2 u_resolution;
layout(location = 0) out vec4 out_color;

const int MAX_STEPS = 96;
const float MAX_DISTANCE = 40.0;
const float SURFACE_EPSILON = 0.001;
const vec3 SUN_DIRECTION = vec3(0.57735, 0.57735, -0.57735);

float sd_round_box(vec3 p, vec3 half_size, float radius)
{
    vec3 q = abs(p) - half_size;
    return length(max(q, vec3(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0) - radius;
}

float sd_plane(vec3 p)
{
    return p.y + 1.0;
}

vec2 rotate(vec2 p, float angle)
{
    float c = cos(angle);
    float s = sin(angle);
    return vec2(c * p.x - s * p.y, s * p.x + c * p.y);
}

float scene(vec3 p)
{
    vec3 box_point = p;
    box_point.xz = rotate(box_point.xz, u_time * 0.5);
    float box = sd_round_box(box_point, vec3(0.6, 0.6, 0.6), 0.1);
    vec3 column_point = p - vec3(2.0, 0.0, 1.0);
    column_point.xz = rotate(column_point.xz, column_point.y * 1.5);
    float column = sd_round_box(column_point, vec3(0.25, 1.5, 0.25), 0.05);
    return min(min(box, column), sd_plane(p));
}

vec3 normal_at(vec3 p)
{
    const vec2 e = vec2(0.001, 0.0);
    return normalize(vec3(scene(p + e.xyy) - scene(p - e.xyy),
                          scene(p + e.yxy) - scene(p - e.yxy),
                          scene(p + e.yyx) - scene(p - e.yyx)));
}

float soft_shadow(vec3 origin, vec3 direction)
{
    float result = 1.0;
    float t = 0.02;
    for (int i = 0; i < 48; i++) {
        float h = scene(origin + direction * t);
        result = min(result, 8.0 * h / t);
        t += clamp(h, 0.02, 0.5);
        if (result < 0.001 || t > 10.0)
            break;
    }
    return clamp(result, 0.0, 1.0);
}

float ambient_occlusion(vec3 p, vec3 n)
{
    float occlusion = 0.0;
    float weight = 1.0;
    for (int i = 1; i <= 5; i++) {
        float distance_along = 0.06 * float(i);
        occlusion += weight * (distance_along - scene(p + n * distance_along));
        weight *= 0.6;
    }
    return clamp(1.0 - 2.5 * occlusion, 0.0, 1.0);
}

void main()
{
    vec2 p = (v_uv * 2.0 - 1.0) * vec2(u_resolution.x / u_resolution.y, 1.0);
    vec3 eye = vec3(4.0 * sin(u_time * 0.2), 1.2, -4.0 * cos(u_time * 0.2));
    vec3 forward = normalize(vec3(0.0, 0.0, 0.0) - eye);
    vec3 right = normalize(cross(vec3(0.0, 1.0, 0.0), forward));
    vec3 up = cross(forward, right);
    vec3 direction = normalize(p.x * right + p.y * up + 1.8 * forward);

    float t = 0.0;
    bool hit = false;
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = scene(eye + direction * t);
        if (d < SURFACE_EPSILON) {
            hit = true;
            break;
        }
        t += d;
        if (t > MAX_DISTANCE)
            break;
    }

    vec3 sky = mix(vec3(0.55, 0.65, 0.8), vec3(0.15, 0.2, 0.35), clamp(direction.y * 2.0, 0.0, 1.0));
    vec3 color = sky;
    if (hit) {
        vec3 position = eye + direction * t;
        vec3 n = normal_at(position);
        float diffuse = max(dot(n, SUN_DIRECTION), 0.0);
        float shadow = soft_shadow(position + n * 0.01, SUN_DIRECTION);
        float occlusion = ambient_occlusion(position, n);
        vec3 albedo = position.y < -0.99 ? vec3(0.4) + 0.1 * mod(floor(position.x) + floor(position.z), 2.0)
                                         : vec3(0.8, 0.35, 0.2);
        vec3 lit = albedo * (diffuse * shadow * vec3(1.0, 0.9, 0.75) + occlusion * 0.25 * sky);
        float fog = 1.0 - exp(-0.02 * t * t);
        color = mix(lit, sky, fog);
    }
    out_color = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
