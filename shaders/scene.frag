#version 460
// Scene shading: Cook-Torrance with white point lights (inverse-square falloff, summed per
// light) plus image based lighting from the room's probe (split sum).
#include "brdf.glsl"
#include "layout.glsl"

layout(location = VARY_POSITION) in vec3 v_position;
layout(location = VARY_NORMAL) in vec3 v_normal;
layout(location = VARY_TANGENT) in vec3 v_tangent;
layout(location = VARY_UV) in vec2 v_uv;
layout(location = VARY_MATERIAL) flat in uint v_material;

layout(location = U_SCENE_EYE) uniform vec3 u_eye;
layout(location = U_SCENE_LIGHT_COUNT) uniform int u_light_count;
// IBL scale of the room's (x) and the corridor's (y) probe; 0 while rendering the probes.
layout(location = U_SCENE_IBL) uniform vec2 u_ibl;
layout(location = U_SCENE_PREFILTER_LOD) uniform float u_prefilter_lod; // last mip of the pre-filtered maps
layout(location = U_SCENE_PROBE_SPLIT) uniform float u_probe_split;   // z where the corridor's probe takes over
// xyz = position, w = intensity (from the timeline: lights switch on one by one).
layout(location = U_SCENE_LIGHTS) uniform vec4 u_lights[LIGHT_MAX];

// Material layers (Vertex.material): albedo (sRGB), surface (r metalness, g roughness,
// b height), tangent-space normal * 0.5 + 0.5.
layout(binding = TEX_ALBEDO) uniform sampler2DArray u_albedo;
layout(binding = TEX_SURFACE) uniform sampler2DArray u_surface;
layout(binding = TEX_NORMAL) uniform sampler2DArray u_normal;
layout(binding = TEX_IRRADIANCE) uniform samplerCube u_irradiance;
layout(binding = TEX_PREFILTERED) uniform samplerCube u_prefiltered;
layout(binding = TEX_BRDF_LUT) uniform sampler2D u_brdf_lut;
layout(binding = TEX_CORRIDOR_IRRADIANCE) uniform samplerCube u_corridor_irradiance;
layout(binding = TEX_CORRIDOR_PREFILTERED) uniform samplerCube u_corridor_prefiltered;

layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    vec3 uvw = vec3(v_uv, float(v_material));
    vec3 albedo = texture(u_albedo, uvw).rgb;
    vec2 surface = texture(u_surface, uvw).rg;
    float metalness = surface.r, roughness = surface.g;
    // TBN from the stored tangent and a bitangent rebuilt by a cross product.
    vec3 n = normalize(v_normal);
    vec3 t = normalize(v_tangent - n * dot(n, v_tangent));
    n = normalize(mat3(t, cross(n, t), n) * (texture(u_normal, uvw).xyz * 2.0 - 1.0));
    vec3 v = normalize(u_eye - v_position);
    float nv = max(dot(n, v), 1e-4);
    vec3 f0 = mix(vec3(0.04), albedo, metalness);
    // alpha = r^2 (kept above zero: a perfect mirror has no finite point-light highlight).
    float alpha = max(roughness * roughness, 2e-3);
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;

    vec3 color = vec3(0);
    for (int i = 0; i < u_light_count; ++i) {
        vec3 to_light = u_lights[i].xyz - v_position;
        float d2 = dot(to_light, to_light);
        vec3 l = to_light * inversesqrt(d2);
        float nl = dot(n, l);
        if (nl > 0.0) {
            vec3 h = normalize(l + v);
            vec3 f = fresnel_schlick(max(dot(h, v), 0.0), f0);
            vec3 specular = ndf_ggx(max(dot(n, h), 0.0), alpha) * geometry_smith(nv, nl, k) * f /
                            (4.0 * nv * nl);
            vec3 kd = (1.0 - f) * (1.0 - metalness);
            color += (kd * albedo / PI + specular) * (u_lights[i].w / d2) * nl;
        }
    }

    // IBL. kd from Fresnel-Schlick at n.v with the roughness-limited F90 of the split sum;
    // the table scales and biases F0 (eq. 3.4).
    vec3 f = f0 + (max(vec3(1.0 - roughness), f0) - f0) * pow(1.0 - nv, 5.0);
    vec3 kd = (1.0 - f) * (1.0 - metalness);
    vec2 lut = texture(u_brdf_lut, vec2(nv, roughness)).rg;
    vec3 r = reflect(-v, n);
    float lod = roughness * u_prefilter_lod;
    float w = clamp(v_position.z - u_probe_split + 0.5, 0.0, 1.0); // 1 = corridor probe
    vec3 irradiance = vec3(0), prefiltered = vec3(0);
    if (w < 1.0) {
        irradiance = textureLod(u_irradiance, n, 0.0).rgb * (1.0 - w) * u_ibl.x;
        prefiltered = textureLod(u_prefiltered, r, lod).rgb * (1.0 - w) * u_ibl.x;
    }
    if (w > 0.0) {
        irradiance += textureLod(u_corridor_irradiance, n, 0.0).rgb * w * u_ibl.y;
        prefiltered += textureLod(u_corridor_prefiltered, r, lod).rgb * w * u_ibl.y;
    }
    color += kd * irradiance * albedo + prefiltered * (f0 * lut.x + lut.y);
    out_color = vec4(color, 1.0);
}
