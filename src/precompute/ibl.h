// Image based lighting precalc (thesis 2.1.9-2.1.11, 3.1): irradiance cube, GGX pre-filtered
// cube, split-sum BRDF table, from an environment probe (render/probe_pass.h renders those).
// Every stage takes any input cube map (the tests feed constant environments). Sizes and sample counts: src/config.h, lighting.
#pragma once

// Compiles the three compute programs; false if one failed. Call once with a current context.
bool ibl_init();

// Irradiance cube (IRRADIANCE_SIZE, RGBA16F, one mip) of `environment` (face size
// `environment_size`, full mip chain), eq. 3.1. Stored: E / pi (see shaders/irradiance.comp).
unsigned ibl_irradiance(unsigned environment, int environment_size);
// Pre-filtered cube (PREFILTER_SIZE, PREFILTER_LEVELS mips, RGBA16F): mip m holds roughness
// m / (PREFILTER_LEVELS - 1).
unsigned ibl_prefilter(unsigned environment, int environment_size);
// The BRDF table (BRDF_LUT_SIZE^2, RG16F): texel (i, j) holds n.v = (i + 0.5) / size,
// roughness = (j + 0.5) / size; red = scale, green = bias of F0.
unsigned ibl_brdf_lut();
