#version 460
// Scene shading. The foundation's first material: Lambert plus a GGX highlight from white point
// lights with inverse-square falloff; the PBR issue extends it to the full Cook-Torrance + IBL.

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec3 v_tangent;
layout(location = 3) in vec2 v_uv;
layout(location = 4) flat in uint v_material;

layout(location = 2) uniform vec3 u_eye;
layout(location = 3) uniform int u_light_count;
// xyz = position, w = intensity (from the timeline: lights switch on one by one).
layout(location = 40) uniform vec4 u_lights[16];
// Per material: albedo.rgb, w = roughness.
layout(location = 60) uniform vec4 u_materials[8];

layout(location = 0) out vec4 out_color;

const float PI = 3.14159265;

void main()
{
    vec3 n = normalize(v_normal);
    vec3 v = normalize(u_eye - v_position);
    vec4 material = u_materials[v_material];
    vec3 albedo = material.rgb;
    float alpha = material.w * material.w;
    // A checker from the uv, so that motion and texture coordinates read in the frame.
    vec2 cell = floor(v_uv * 2.0);
    albedo *= 0.8 + 0.2 * mod(cell.x + cell.y, 2.0);

    vec3 color = albedo * 0.02;
    for (int i = 0; i < u_light_count; ++i) {
        vec3 to_light = u_lights[i].xyz - v_position;
        float d2 = dot(to_light, to_light);
        vec3 l = to_light * inversesqrt(d2);
        vec3 h = normalize(l + v);
        float nl = max(dot(n, l), 0.0);
        float nh = max(dot(n, h), 0.0);
        float a2 = alpha * alpha;
        float denom = nh * nh * (a2 - 1.0) + 1.0;
        float ndf = a2 / (PI * denom * denom);
        vec3 radiance = vec3(u_lights[i].w / d2);
        color += (albedo / PI + 0.04 * ndf * 0.25) * radiance * nl;
    }
    out_color = vec4(color, 1.0);
}
