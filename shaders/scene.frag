#version 460
// Scene shading: Cook-Torrance with white point lights (inverse-square falloff, summed per
// light, each shadowed by its cube), image based lighting from the probes (split sum) darkened
// by ambient occlusion, and the lamps' and the visor's emission.
#include "../src/config.h"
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
layout(location = U_SCENE_PROBES) uniform vec2 u_probes; // the probes this draw blends: [x, y)
layout(location = U_SCENE_LIGHT_RANGE) uniform float u_light_range; // metres
layout(location = U_SCENE_LAMP_LAYER) uniform float u_lamp_layer; // the first lamp's material
// xyz = position, w = intensity (from the timeline: lights switch on one by one). Only the
// lights that are on.
layout(location = U_SCENE_LIGHTS) uniform vec4 u_lights[LIGHT_MAX];
// Each light's cube in u_shadow plus 1; 0: unshadowed.
layout(location = U_SCENE_LIGHT_SHADOW) uniform float u_light_shadow[LIGHT_MAX];
// Radiance per albedo of light i's lamp (material u_lamp_layer + i) and of the visor.
layout(location = U_SCENE_EMISSION) uniform float u_emission[LIGHT_MAX];
layout(location = U_SCENE_VISOR) uniform float u_visor;
// The occupancy volume's box (low corner, 1 / size; scale 0: no volume) and the robot's spheres.
layout(location = U_SCENE_OCCLUSION_MIN) uniform vec3 u_occlusion_min;
layout(location = U_SCENE_OCCLUSION_SCALE) uniform vec3 u_occlusion_scale;
layout(location = U_SCENE_SPHERE_COUNT) uniform int u_sphere_count;
layout(location = U_SCENE_SPHERES) uniform vec4 u_spheres[AO_SPHERES_MAX];

// Material layers (Vertex.material): albedo (sRGB) with the metalness in alpha, tangent-space
// normal * 0.5 + 0.5 with the roughness in alpha.
layout(binding = TEX_ALBEDO) uniform sampler2DArray u_albedo;
layout(binding = TEX_NORMAL) uniform sampler2DArray u_normal;
layout(binding = TEX_IRRADIANCE) uniform samplerCube u_irradiance;
layout(binding = TEX_PREFILTERED) uniform samplerCube u_prefiltered;
layout(binding = TEX_BRDF_LUT) uniform sampler2D u_brdf_lut;
layout(binding = TEX_CORRIDOR_IRRADIANCE) uniform samplerCube u_corridor_irradiance;
layout(binding = TEX_CORRIDOR_PREFILTERED) uniform samplerCube u_corridor_prefiltered;
layout(binding = TEX_SHADOW) uniform samplerCubeArrayShadow u_shadow;
layout(binding = TEX_OCCLUSION) uniform sampler3D u_occlusion;

layout(location = FRAG_COLOR) out vec4 out_color;

void main()
{
    // Lamp i carries material u_lamp_layer + i and samples the lamp layer.
    float m = float(v_material), lamp = m - u_lamp_layer;
    vec3 uvw = vec3(v_uv, min(m, u_lamp_layer));
    vec4 albedo_metal = texture(u_albedo, uvw);
    vec3 albedo = albedo_metal.rgb;
    float metalness = albedo_metal.a;
    // TBN from the stored tangent and a bitangent rebuilt by a cross product.
    vec3 g = normalize(v_normal);
    vec3 t = normalize(v_tangent - g * dot(g, v_tangent));
    vec3 b = cross(g, t);
    vec4 normal_rough = texture(u_normal, uvw);
    vec3 tn = normal_rough.xyz * 2.0 - 1.0;
    // Specular anti-aliasing (Toksvig's idea in the von Mises-Fisher form of Neubelt and
    // Pettineo 2013): the mips average unit normals, and the shorter the mean (length l), the
    // wider the normals under the pixel spread, kappa = (3 l - l^3) / (1 - l^2); the lobe widens
    // by alpha^2 += 2 / kappa (alpha = roughness^2). Less the 8-bit rounding of a single texel (0.008 of 1 - l^2),
    // which is not spread.
    float mean = length(tn);
    float spread = max(1.0 - mean * mean - 0.008, 0.0) / max(3.0 * mean - mean * mean * mean, 1e-3);
    float roughness = normal_rough.a * normal_rough.a;
    roughness = sqrt(sqrt(roughness * roughness + 2.0 * spread));
    vec3 n = normalize(mat3(t, b, g) * tn);
    vec3 v = normalize(u_eye - v_position);
    float nv = clamp(dot(n, v), 1e-4, 1.0);
    vec3 f0 = mix(vec3(0.04), albedo, metalness);
    // alpha = r^2 (kept above zero: a perfect mirror has no finite point-light highlight).
    float alpha = max(roughness * roughness, 2e-3);
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;

    // A lamp's diffuser is the light it hangs over (the point light stands for the panel): its
    // light does not light it, lest the panel shine twice, once by its emission and once lit a
    // few centimetres from its own light, and the probes see every lamp ablaze (their image
    // based light would then hold the lamps' light a second time).
    float lit_by_lights = lamp < 0.0 ? 1.0 : 0.0;
    vec3 color = vec3(0);
    float reach4 = pow(u_light_range, 4.0);
    for (int i = 0; i < u_light_count; ++i) {
        vec3 to_light = u_lights[i].xyz - v_position;
        float d2 = dot(to_light, to_light);
        vec3 l = to_light * inversesqrt(d2);
        float nl = dot(n, l);
        // A light reaches u_light_range metres: its inverse-square falloff windowed by
        // (1 - (d / range)^4)^2 (Karis 2013), so that it fades to exactly nothing there and the
        // corridor's far lamps cost nothing (the scene pass leaves them out of the draw).
        float window = clamp(1.0 - d2 * d2 / reach4, 0.0, 1.0);
        if (nl > 0.0 && window > 0.0) {
            // Shadow: four taps of the light's cube (each a bilinear 2x2 comparison), spread
            // SHADOW_SOFTNESS texels around the point in its own plane (each tap's distance is
            // the plane's there: a tilted receiver does not shadow itself), the point first
            // moved a texel along the normal.
            float lit = 1.0;
#if LOOK_SHADOWS
            // (u_light_shadow: the cube plus 1, plus .5 for the soft kernel; else one centred tap)
            float cube = u_light_shadow[i];
            int taps = cube > 0.0 ? fract(cube) > 0.0 ? 4 : 1 : 0;
            float texel = sqrt(d2) * (2.0 / SHADOW_SIZE), spread = taps > 1 ? 2.0 * SHADOW_SOFTNESS : 0.0;
            vec3 p = v_position - u_lights[i].xyz + g * texel;
            for (int j = 0; j < taps; ++j) {
                vec3 q = p + (t * float(j & 1) + b * float(j >> 1) - (t + b) * 0.5) * (texel * spread);
                lit -= (1.0 - texture(u_shadow, vec4(q, floor(cube) - 1.0), length(q) / SHADOW_FAR)) /
                       float(taps);
            }
#endif
            vec3 h = normalize(l + v);
            vec3 f = fresnel_schlick(max(dot(h, v), 0.0), f0);
            vec3 specular = ndf_ggx(max(dot(n, h), 0.0), alpha) * geometry_smith(nv, nl, k) * f /
                            (4.0 * nv * nl);
            vec3 kd = (1.0 - f) * (1.0 - metalness);
            color += (kd * albedo / PI + specular) *
                     (u_lights[i].w / d2 * nl * lit * window * window * lit_by_lights);
        }
    }

    // IBL. kd from Fresnel-Schlick at n.v with the roughness-limited F90 of the split sum;
    // the table scales and biases F0 (eq. 3.4).
    vec3 f = f0 + (max(vec3(1.0 - roughness), f0) - f0) * pow(1.0 - nv, 5.0);
    vec3 kd = (1.0 - f) * (1.0 - metalness);
    vec2 lut = texture(u_brdf_lut, vec2(nv, roughness)).rg;
    vec3 r = reflect(-v, n);
    float lod = roughness * u_prefilter_lod;
    // The draw says which probes its pixels can need (u_probes): loops that run once or not at
    // all, not `if`s (llvmpipe runs every `if`, but skips a loop its whole draw leaves out).
    float w = clamp(v_position.z - u_probe_split + 0.5, 0.0, 1.0); // 1 = corridor probe
    vec3 irradiance = vec3(0), prefiltered = vec3(0);
    // (two loops rather than one over sampler arrays, which crashes llvmpipe's compiler)
    for (int once = int(u_probes.x); once < 1; ++once) {
        irradiance = textureLod(u_irradiance, n, 0.0).rgb * (1.0 - w) * u_ibl.x;
        prefiltered = textureLod(u_prefiltered, r, lod).rgb * (1.0 - w) * u_ibl.x;
    }
    for (int once = int(u_probes.y); once > 1; --once) {
        irradiance += textureLod(u_corridor_irradiance, n, 0.0).rgb * w * u_ibl.y;
        prefiltered += textureLod(u_corridor_prefiltered, r, lod).rgb * w * u_ibl.y;
    }

    // Ambient occlusion, on the image based light only. The static geometry: one cone along the
    // normal through the occupancy volume's mips, a sample per mip at a distance of as many
    // voxels as the mip's cell is wide (a cone of about 53 degrees), composited front to back.
    // The robot: each sphere (centre c at distance d, radius r) hides the cosine-weighted share
    // (n.c / d) (r / d)^2 of the sky of a point that sees it whole.
    float ao = 1.0;
#if LOOK_AO
    float occupied = 0.0;
    for (int i = 1; i <= (u_occlusion_scale.x > 0.0 ? AO_CONE_STEPS : 0); ++i) {
        float reach = AO_VOXEL * exp2(float(i));
        vec3 at = (v_position + g * reach - u_occlusion_min) * u_occlusion_scale;
        occupied += (1.0 - occupied) * textureLod(u_occlusion, at, float(i)).r;
    }
    ao = 1.0 - occupied * AO_STRENGTH;
    // (no spheres for the robot itself, nor where it is too far: the scene pass's count)
    for (int i = 0; i < u_sphere_count; ++i) {
        vec3 c = u_spheres[i].xyz - v_position;
        float d = max(length(c), u_spheres[i].w);
        ao *= 1.0 - clamp(dot(g, c) / d, 0.0, 1.0) * (u_spheres[i].w * u_spheres[i].w) / (d * d);
    }
#endif
    color += (kd * irradiance * albedo + prefiltered * (f0 * lut.x + lut.y)) * ao;

    // Emission, scaled by the albedo so that a lamp's dark rim and the visor's frame do not glow.
    float e = lamp >= 0.0 ? u_emission[int(lamp)] : m == float(LAYOUT_MAT_ROBOT_EYE) ? u_visor : 0.0;
    out_color = vec4(color + albedo * e, 1.0);
}
