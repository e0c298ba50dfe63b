// Every switch of the intro, in one place (see STYLE.md: one list, tested with #if, -Wundef).
// Sub-switches derive from the master switches the build sets; a build never sets them directly.
// Costs are packed bytes measured by the size ledger when the switch was last flipped.
#pragma once

// ---- master switches, set by CMakeLists.txt per target ---------------------------------------
// INTRO_SHIP: 1 for build/intro.exe (the compo build), 0 for everything else.
#ifndef INTRO_SHIP
#define INTRO_SHIP 0
#endif
// INTRO_CAPTURE: 1 for build/intro-test.exe: adds `/capture T WxH FILE.bmp`.
#ifndef INTRO_CAPTURE
#define INTRO_CAPTURE 0
#endif
// INTRO_HEADLESS: 1 for the native Linux runner and tests.
#ifndef INTRO_HEADLESS
#define INTRO_HEADLESS 0
#endif

// ---- derived switches ------------------------------------------------------------------------
// The ship build embeds minified shaders; edit/test builds may embed readable ones.
#define SHADERS_MINIFIED INTRO_SHIP
// GL error strings and shader info logs: only where a person or a test reads them.
#define GL_DIAGNOSTICS (!INTRO_SHIP)
// Extra scenes (the material test grid) for the runner and the test exe, not the compo exe.
#define EXTRA_SCENES (!INTRO_SHIP)
// intro::stats() bookkeeping (counts for `intro-headless info` and the tests).
#define INTRO_STATS (!INTRO_SHIP)

// ---- presentation ----------------------------------------------------------------------------
#define ASPECT_W 16
#define ASPECT_H 9
#define WINDOWED_WIDTH 1280 // `intro.exe /w`
#define WINDOWED_HEIGHT 720

// ---- lighting (PBR + IBL precalc, src/precompute/ibl.cpp) -------------------------------------
// Sized for Mesa llvmpipe on 2 cores: the four IBL stages together take about a second there.
#define PROBE_SIZE 128            // environment probe cube face (RGBA16F, full mip chain)
#define PROBE_NEAR 0.05f
#define PROBE_FAR 100.f
#define IRRADIANCE_SIZE 32        // irradiance cube face (eq. 3.1)
#define IRRADIANCE_PHI_STEPS 64   // N1: phi over [0, 2 pi)
#define IRRADIANCE_THETA_STEPS 16 // N2: theta over [0, pi / 2)
#define PREFILTER_SIZE PROBE_SIZE // mip 0 = roughness 0 = the probe itself
#define PREFILTER_LEVELS 6        // roughness = level / (levels - 1): 128, 64, 32, 16, 8, 4
#define PREFILTER_SAMPLES 64      // GGX importance samples (Hammersley) per texel, levels >= 1
#define BRDF_LUT_SIZE 64          // x = n.v, y = roughness, samples at texel centres
#define BRDF_LUT_SAMPLES 512
#define EXPOSURE 1.0f             // scene radiance scale before the tone curve
// Two probes, one per light group (light transport is linear: a probe lit by one group at
// full intensity, scaled at run time by that group's current intensity, stays exact for it).
// Room probe: room centre, 1.2 m up (the robot's chest; probes see the room without the robot),
// lit by the room's lights. Corridor probe: in the corridor's near part, lit by its lights.
// Surfaces blend from the room's probe to the corridor's over 1 m around z = PROBE_SPLIT_Z.
#define PROBE_POINT 0.f, 1.2f, 0.f
#define CORRIDOR_PROBE_POINT 0.f, 1.2f, 14.f
#define PROBE_SPLIT_Z 4.f

// ---- content (src/content) ---------------------------------------------------------------
// Side of every material layer (albedo, surface, normal maps are TEXTURE_SIZE^2 RGBA8 each).
// CPU cost at 512: about 0.3 s for all ten layers natively (-O2, on a loaded 2-core machine);
// memory 1 MiB per map, plus 6 MiB of float scratch while a layer is generated.
#ifndef TEXTURE_SIZE
#define TEXTURE_SIZE 512
#endif
#if TEXTURE_SIZE & (TEXTURE_SIZE - 1) || TEXTURE_SIZE < 64
#error TEXTURE_SIZE must be a power of two >= 64 (the generators wrap with masks)
#endif

// Rewriting steps of the robot's L-system (content/robot.cpp). 5 yields the full robot;
// fewer steps leave non-terminal symbols that instantiate nothing (a smaller robot).
#define ROBOT_LSYSTEM_STEPS 5

// Point lights exported by content_lights(): room first, then the corridor near to far.
#define ROOM_LIGHT_COUNT 2
#define CORRIDOR_LIGHT_COUNT 10
#define CONTENT_LIGHT_COUNT (ROOM_LIGHT_COUNT + CORRIDOR_LIGHT_COUNT)

// World units (metres) per repeat of the tiling room materials.
#define TREAD_UV_SCALE 0.5f
#define BRICK_UV_SCALE 1.0f
