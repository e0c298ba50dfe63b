#version 460
struct Material {
    vec3 albedo;
    float roughness;
    float metalness;
};
struct Light { vec3 position; vec3 color; float intensity; };
layout(location = 0) in vec3 vPos;
layout(location = 0) out vec4 fragColor;
Material makeMaterial(vec3 albedo)
{
    Material m;
    m.albedo = albedo;
    m.roughness = 0.5;
    m.metalness = 0.0;
    return m;
}
vec3 shade(Material m, Light l)
{
    vec3 d = l.position - vPos;
    float att = l.intensity / max(dot(d, d), 0.0001);
    return m.albedo * l.color * att * (1.0 - m.metalness) * (1.0 - m.roughness * 0.5);
}
void main()
{
    Light l = Light(vec3(1.0, 2.0, 3.0), vec3(1.0, 1.0, 1.0), 10.0);
    Material m = makeMaterial(vec3(0.8, 0.1, 0.1));
    fragColor = vec4(shade(m, l), 1.0);
}
