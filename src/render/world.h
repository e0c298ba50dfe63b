// What the passes draw, built at precalc: the generated content on the GPU, the precomputed
// lighting, and the drawables the scene chose (src/scenes: each scene's build fills them).
#pragma once
#include "content/lights.h"
#include "render/gpu_mesh.h"
#include "render/materials.h"

// The image based lighting textures (GL names) of each light group's probe (src/precompute):
// the probe cube (PROBE_SIZE, RGBA16F, full mip chain), its irradiance cube and pre-filtered
// cube (PREFILTER_LEVELS mips), and the one BRDF table.
struct IblMaps {
    unsigned probe[LIGHT_GROUP_COUNT], irradiance[LIGHT_GROUP_COUNT],
        prefiltered[LIGHT_GROUP_COUNT];
    unsigned brdf_lut;
};

struct Drawable {
    GpuMesh mesh;
    bool skinned; // drawn with FrameInputs::joints; static meshes with identity
};
const int WORLD_DRAWABLES_MAX = 4;

struct World {
    // Generated content (core: the generate stage).
    Materials content_materials; // every layer of content/content.h's MaterialId
    GpuMesh room, robot;
    // Precomputed lighting (core: the precompute stages).
    IblMaps ibl;
    // What the scene draws (Scene::build).
    const Materials* materials; // the drawables' material layers
    Drawable drawables[WORLD_DRAWABLES_MAX];
    int drawable_count;
    // Drawn behind everything before the drawables (null: the clear colour). A pointer, so that
    // the compo exe, whose scene has none, links no background program.
    void (*background)(const World& world, const glm::mat4& view_projection);

    // ---- the look (issue 13) ----------------------------------------------------------------
    // Set by the scene's build, for the bakes that follow it: the lights whose static shadows
    // are baked (FrameInputs::lights[i] must then sit at shadow_lights[i]), and the box the
    // ambient occlusion volume covers (empty: no volume).
    glm::vec3 shadow_lights[LIGHT_MAX];
    int shadow_light_count;
    // How far the lights reach (metres; 0: no limit): the falloff is windowed to zero there, and
    // each slice of a static mesh is lit by the lights within reach (render/gpu_mesh.h).
    float light_range;
    glm::vec3 occlusion_min, occlusion_max;
    // Baked after the scene's build (core: the shadow and occlusion stages): the shadow cubes
    // (a depth cube map array: a cube per shadow light, then SHADOW_CASTERS cubes that the
    // shadow pass redraws per frame with the robot) and the occupancy volume (R8, 3D, mips).
    unsigned shadow_cubes, occlusion;
};

// Adds a drawable to the world's list.
void world_add(World& world, const GpuMesh& mesh, bool skinned);
