// Every switch of the intro, in one place (see STYLE.md: one list, tested with #if, -Wundef).
// Each build switch carries its measured cost in packed bytes (see "Costs" below).
#pragma once

// ---- build switches, set by CMakeLists.txt's intro_variant() per build ----------------------
// Each is independent; the defaults are the compo exe's (build/intro.exe). What each build sets:
//   intro.exe           (none)
//   intro-test.exe      INTRO_CAPTURE INTRO_LOG          the compo build plus /capture and a log
//   intro-headless, tests INTRO_LOG INTRO_HOST_GL INTRO_EXTRA_SCENES INTRO_STATS
//   intro-edit          the same plus INTRO_EDIT
// Whether the embedded shaders are minified is not a C switch: the variant picks which header
// tools/glslmin generates (CMakeLists.txt, `SHADERS minified|readable`).
// Costs: the packer's compressed stream (code + data + import names) of the compo exe with the
// switch flipped on, against 16,942 bytes without (measured 2026-12-15).

// `/capture T WxH FILE.bmp` in the exe (src/platform/win32): +379 bytes.
#ifndef INTRO_CAPTURE
#define INTRO_CAPTURE 0
#endif
// A log the makers read: the driver's info log of a rejected shader and the first frame's timing
// go to the log sink (the runner's stderr; intro-test.exe writes intro-test.log beside itself).
// The compo exe checks every program too, but only says so in its message box. +280 bytes.
#ifndef INTRO_LOG
#define INTRO_LOG 0
#endif
// The GL entry points only the runner and the tests call (read-backs, timing, renderer name,
// debug output) join the GL table: +26 bytes.
#ifndef INTRO_HOST_GL
#define INTRO_HOST_GL 0
#endif
// The test scenes of src/scenes/ beyond the intro (materials, robot): their rows in the scene
// table (src/scenes/scene_table.cpp) and their translation units (src/scenes/extra/): +1,516
// bytes (measured 2026-12-14 against 16,556).
#ifndef INTRO_EXTRA_SCENES
#define INTRO_EXTRA_SCENES 0
#endif
// intro::stats() bookkeeping (counts for `intro-headless info` and the tests): +64 bytes
// (measured 2026-12-14 against 16,556).
#ifndef INTRO_STATS
#define INTRO_STATS 0
#endif
// The live edit mode (build/intro-edit only, src/platform/edit): every program's sources come
// from disk through edit_program (src/core/edit.h) and reload; the frame takes a free camera and
// the pass switches. Never on in an exe: 0 bytes there.
#ifndef INTRO_EDIT
#define INTRO_EDIT 0
#endif

// ---- presentation ----------------------------------------------------------------------------
#define ASPECT_W        16
#define ASPECT_H        9
#define WINDOWED_WIDTH  1280 // `intro.exe /w`
#define WINDOWED_HEIGHT 720

// ---- lighting (PBR + IBL precalc, src/precompute/ibl.cpp) -------------------------------------
// Sized for Mesa llvmpipe on 2 cores: the four IBL stages together take about a second there.
#define PROBE_SIZE             128 // environment probe cube face (RGBA16F, full mip chain)
#define PROBE_NEAR             0.05f
#define PROBE_FAR              100.f
#define IRRADIANCE_SIZE        32         // irradiance cube face (eq. 3.1)
#define IRRADIANCE_PHI_STEPS   64         // N1: phi over [0, 2 pi)
#define IRRADIANCE_THETA_STEPS 16         // N2: theta over [0, pi / 2)
#define PREFILTER_SIZE         PROBE_SIZE // mip 0 = roughness 0 = the probe itself
#define PREFILTER_LEVELS       6          // roughness = level / (levels - 1): 128, 64, 32, 16, 8, 4
#define PREFILTER_SAMPLES      64 // GGX importance samples (Hammersley) per texel, levels >= 1
#define BRDF_LUT_SIZE          64 // x = n.v, y = roughness, samples at texel centres
#define BRDF_LUT_SAMPLES       512
#define EXPOSURE               1.0f // scene radiance scale before the tone curve
// The two environment probes (one per light group) and where they blend: src/content/lights.h.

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

// The point lights, their groups and schedule: src/content/lights.h.

// World units (metres) per repeat of the tiling room materials.
#define TREAD_UV_SCALE 0.5f
#define BRICK_UV_SCALE 1.0f

// ---- the look (issue 13: shadows, occlusion, lamps, bloom, exposure, anti-aliasing, grading) --
// The shaders read this file too (scene.frag, post.frag and shadow.frag include it; glslmin
// folds the defines), so it holds only #defines that are valid GLSL as well as C++. Each LOOK_
// switch is 1 (on) or 0 (off); its cost: the packer's compressed code + data + import names of
// the compo exe with the switch as here against flipped (measured 2026-12-15 before the rebase
// onto the direction and the music; the switches' code has not changed since). In all, on
// today's main: a packed stream of 31,233 bytes against main's 26,814 (+4,419; intro.exe 34,816
// against 30,208 bytes); the part no switch removes (emission, exposure, the flicker, the slices
// lit by the lights in reach, specular AA) was 2,185 bytes of it then.
// Cube shadow maps for the point lights (src/render/shadow_pass.cpp): +894 bytes.
#define LOOK_SHADOWS 1
// Ambient occlusion, the baked volume and the robot's spheres (src/precompute/occlusion.cpp):
// +857 bytes.
#define LOOK_AO 1
// The bloom mip chain (src/render/bloom_pass.cpp): +303 bytes.
#define LOOK_BLOOM 1
// Post anti-aliasing (src/render/aa_pass.cpp): +289 bytes.
#define LOOK_FXAA 1
// Vignette: +12 bytes.
#define LOOK_VIGNETTE 1
// Film grain that dithers the 8-bit output: +110 bytes.
#define LOOK_GRAIN 1
// Chromatic aberration: off, it reads the HDR target three times (the post pass +50 %, the
// frame +3 % on llvmpipe); on: +14 bytes.
#define LOOK_CHROMATIC_ABERRATION 0

// How far the intro's point lights reach (metres, World::light_range): their falloff is windowed
// to zero there (scene.frag). Meshes go up in slices at least MESH_SLICE metres long along z
// (the room builds its corridor in such lengths), each drawn with the lights that reach it
// (src/render/gpu_mesh.h).
#define LIGHT_RANGE 7.f
#define MESH_SLICE  2.5f

// Shadows: one cube per light of the scene's static lights (static geometry, rendered once at
// precalc) plus SHADOW_CASTERS cubes redrawn per frame with the robot for the lights that light
// it most (intensity / distance^2 at its centre). PCF in the receiver's plane: the
// SHADOW_SOFT_LIGHTS lights nearest a draw get four taps SHADOW_SOFTNESS texels out, the others
// one; each tap is a bilinear 2x2 comparison.
#define SHADOW_SIZE        256   // texels per cube face (DEPTH_COMPONENT32F: distance / SHADOW_FAR)
#define SHADOW_NEAR        0.05f // metres
#define SHADOW_FAR         16.f  // metres (the intro's lights reach LIGHT_RANGE)
#define SHADOW_CASTERS     3     // lights per frame whose cubes carry the robot
#define SHADOW_SOFTNESS    1.5f  // PCF radius, texels (a constant angle seen from the light)
#define SHADOW_SOFT_LIGHTS 2

// Ambient occlusion: a volume of the static geometry's occupancy (voxelised at precalc, with
// mips), traced as one cone along the normal; the robot as spheres per joint, per frame.
#define AO_VOXEL      0.125f // metres per voxel side
#define AO_CONE_STEPS 2      // samples along the cone, one per mip from mip 1: reach 2^steps voxels
#define AO_STRENGTH   1.0f

// Bloom: a dual-filter (Kawase) chain from a quarter of the size down BLOOM_LEVELS levels; the
// glow is mixed into the radiance with weight BLOOM_STRENGTH before the tone curve (energy
// preserving).
#define BLOOM_LEVELS   5
#define BLOOM_STRENGTH 0.05f

// Exposure for each space (the camera's: the room, the corridor dark or lit), keyed rather than
// adapted: src/render/look.h says why, README ("The look") how they were measured.
#define EXPOSURE_ROOM          5.5f
#define EXPOSURE_CORRIDOR_DARK 8.0f
#define EXPOSURE_CORRIDOR_LIT  0.9f

// Grading (post.frag), in the display-encoded output: film grain of +-GRAIN_AMOUNT (triangular
// noise, fresh each frame), a vignette darkening the corners by VIGNETTE_AMOUNT, a chromatic
// aberration shifting red out and blue in by CHROMATIC_ABERRATION of the distance to the centre.
#define GRAIN_AMOUNT         0.012f
#define VIGNETTE_AMOUNT      0.35f
#define CHROMATIC_ABERRATION 0.003f
