// The scene pass: the PBR scene program (shaders/scene.vert + scene.frag) drawing the world's
// drawables into the frame's HDR target. Its pieces (render_scene_begin, render_mesh) also
// serve the probe pass and the tests.
#pragma once
#include "render/frame_targets.h"
#include "render/frame_inputs.h"
#include "render/world.h"

// What the scene program lights with.
struct SceneLighting {
    const glm::vec4* lights; // xyz = position, w = intensity (radiant intensity, W/sr-like)
    int light_count;         // <= LIGHT_MAX
    // Probe 0 (room) and 1 (corridor): 0 where the scale is 0.
    unsigned irradiance[LIGHT_GROUP_COUNT], prefiltered[LIGHT_GROUP_COUNT], brdf_lut;
    float ibl[LIGHT_GROUP_COUNT]; // scale of each probe's image based term (0: lights only)
    float probe_split;            // z where probe 1 takes over (1 m blend); huge: probe 0 only
    // ---- the look (issue 13); zero: none ----
    unsigned shadow_cubes;         // World::shadow_cubes
    float light_shadow[LIGHT_MAX]; // per light: its cube plus 1 (0: unshadowed)
    float emission[LIGHT_MAX];     // per light of the table: its lamp's radiance per albedo
    float visor;                   // the visor's radiance per albedo
    unsigned occlusion;            // World::occlusion
    glm::vec3 occlusion_min, occlusion_scale; // its box: low corner, 1 / size
    glm::vec4 spheres[AO_SPHERES_MAX];        // the robot's occluders (xyz centre, w radius)
    int sphere_count;
    glm::vec3 lo, hi;  // the box the draw covers: which probes its pixels blend (zero: at z = 0)
    float light_range; // how far the lights reach (0: no limit)
};

// Compiles the scene program; false if it failed.
bool scene_pass_init();
// The pass: clears the HDR target, draws the sky (if the world has one) and the drawables.
void scene_pass(const World& world, const FrameInputs& frame, FrameTargets& targets);

// Binds the scene program, camera, lights and textures for the render_mesh calls that follow,
// with depth test on, into the bound framebuffer.
void render_scene_begin(const glm::mat4& view_projection, glm::vec3 eye, const Materials& materials,
                        const SceneLighting& lighting);
// `joints` (JOINT_COUNT skinning matrices) for a skinned mesh, null for a static one.
void render_mesh(const GpuMesh& mesh, const glm::mat4* joints);
// One slice of a static mesh (render/gpu_mesh.h).
void render_mesh_slice(const GpuMesh& mesh, int slice);

// The robot as spheres (xyz centre, w radius) for the ambient occlusion it casts on the static
// geometry, from its skinning matrices; returns how many (<= AO_SPHERES_MAX). They darken
// nothing beyond 1.6 m of the pelvis (a sphere's share falls as (r / d)^2: under 3 % beyond six
// radii), so the scene pass gives them only to the slices within that reach.
int scene_robot_spheres(const glm::mat4* joints, glm::vec4* spheres);
