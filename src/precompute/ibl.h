// Image based lighting precalc (thesis 2.1.9-2.1.11, 3.1): environment probe, irradiance cube,
// GGX pre-filtered cube, split-sum BRDF table. Every stage after the probe takes any input cube
// map (the tests feed constant environments). Sizes and sample counts: src/config.h, lighting.
#pragma once
#include <glm/glm.hpp>

// Compiles the three compute programs; false if one failed. Call once with a current context.
bool ibl_init();

// Renders the six 90-degree views from `point` into mip 0 of the RGBA16F cube map `cube`
// (`size`^2 faces, full mip chain), then generates its mips. `draw` renders the scene into the
// bound framebuffer (viewport and clear done) with the given camera.
typedef void (*IblDrawFn)(const glm::mat4& view_projection, glm::vec3 eye, void* user);
void ibl_render_probe(unsigned cube, int size, glm::vec3 point, IblDrawFn draw, void* user);
// The world-to-clip matrix of cube face `face` (+x, -x, +y, -y, +z, -z) seen from `point`:
// pixel (x, y) of the face's framebuffer lands on texel (x, y) of that face.
glm::mat4 ibl_face_view_projection(int face, glm::vec3 point);

// Irradiance cube (IRRADIANCE_SIZE, RGBA16F, one mip) of `environment` (face size
// `environment_size`, full mip chain), eq. 3.1. Stored: E / pi (see shaders/irradiance.comp).
unsigned ibl_irradiance(unsigned environment, int environment_size);
// Pre-filtered cube (PREFILTER_SIZE, PREFILTER_LEVELS mips, RGBA16F): mip m holds roughness
// m / (PREFILTER_LEVELS - 1).
unsigned ibl_prefilter(unsigned environment, int environment_size);
// The BRDF table (BRDF_LUT_SIZE^2, RG16F): texel (i, j) holds n.v = (i + 0.5) / size,
// roughness = (j + 0.5) / size; red = scale, green = bias of F0.
unsigned ibl_brdf_lut();
