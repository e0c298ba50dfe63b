// The one layout of the C++ <-> GLSL interface: every attribute and varying location, uniform
// location, texture/image binding and uniform array size. Included by the shaders
// (`#include "layout.glsl"`) and by C++ alike (src/render, src/precompute), so it holds nothing
// but #defines and comments: valid in both languages. glslmin expands the defines into the
// literals, so the names cost the exe no byte. tests/unit/test_layout.cpp reads the linked
// programs' interfaces back from GL and checks that each name sits where this file says.

// ---- sizes --------------------------------------------------------------------------------------
#define LAYOUT_JOINT_COUNT 23 // == JOINT_COUNT (src/animation/rig.h checks it)
#define LIGHT_MAX 16          // point lights the scene program takes per draw

// ---- vertex attributes: the Vertex layout (src/content/mesh.h, src/render/gpu_mesh.cpp) ------
#define ATTR_POSITION 0
#define ATTR_NORMAL 1
#define ATTR_TANGENT 2
#define ATTR_UV 3
#define ATTR_WEIGHTS 4
#define ATTR_JOINTS 5 // uvec4: three joint ids, .w the material
#define ATTR_COUNT 6

// ---- scene program: scene.vert + scene.frag (src/render/scene_pass.cpp) ----------------------
#define U_SCENE_VIEW_PROJECTION 0// mat4
#define U_SCENE_SKINNED 1       // int
#define U_SCENE_EYE 2           // vec3
#define U_SCENE_LIGHT_COUNT 3    // int
#define U_SCENE_IBL 4           // vec2: scale of the room's and the corridor's probe
#define U_SCENE_PREFILTER_LOD 5  // float
#define U_SCENE_PROBE_SPLIT 6    // float
#define U_SCENE_JOINTS 8         // mat4[LAYOUT_JOINT_COUNT]: 8 .. 30
#define U_SCENE_LIGHTS 40        // vec4[LIGHT_MAX]: 40 .. 55
// the look (issue 13)
#define U_SCENE_LIGHT_SHADOW 56  // float[LIGHT_MAX]: 56 .. 71, each light's shadow cube (< 0: none)
#define U_SCENE_EMISSION 72      // float[LIGHT_MAX]: 72 .. 87, each lamp's radiance per albedo
#define U_SCENE_VISOR 88         // float: the visor's radiance per albedo
#define U_SCENE_OCCLUSION_MIN 89 // vec3: the occlusion volume's low corner (metres)
#define U_SCENE_OCCLUSION_SCALE 90 // vec3: 1 / the volume's size (metres)
#define U_SCENE_SPHERE_COUNT 91  // int
#define U_SCENE_SPHERES 92       // vec4[AO_SPHERES_MAX]: 92 .. 107, the robot's occluders
#define U_SCENE_PROBES 108       // vec2: the probes the draw blends, [x, y)
#define U_SCENE_LIGHT_RANGE 109  // float: how far the lights reach (metres)
#define AO_SPHERES_MAX 16
#define U_SCENE_LAMP_LAYER 110   // float: Materials::lamp_layer (a huge number where none)
// The material the scene program lets glow with the visor (src/content/content.h's MaterialId,
// checked there; only the content's materials have a visor that glows).
#define LAYOUT_MAT_ROBOT_EYE 5
// scene.vert -> scene.frag
#define VARY_POSITION 0
#define VARY_NORMAL 1
#define VARY_TANGENT 2
#define VARY_UV 3
#define VARY_MATERIAL 4
#define FRAG_COLOR 0 // every fragment program's one output
// texture units
#define TEX_ALBEDO 0 // and the metalness
#define TEX_NORMAL 1 // and the roughness
#define TEX_IRRADIANCE 2
#define TEX_PREFILTERED 3
#define TEX_BRDF_LUT 4
#define TEX_CORRIDOR_IRRADIANCE 5
#define TEX_CORRIDOR_PREFILTERED 6
#define TEX_SHADOW 7    // samplerCubeArrayShadow: the shadow cubes (src/render/shadow_pass.cpp)
#define TEX_OCCLUSION 8 // sampler3D: the static geometry's occupancy (src/precompute/occlusion.cpp)
#define TEX_SCENE_COUNT 9

// ---- depth-only and voxel programs: scene.vert + shadow.frag / voxel.frag --------------------
#define U_SHADOW_LIGHT 2     // vec3: the light the cube is seen from
#define U_VOXEL_MIN 2        // vec3: the volume's low corner (metres)
#define U_VOXEL_SCALE 3      // float: voxels per metre
#define IMG_VOXEL 0

// ---- full-screen passes: post.vert + post.frag / sky.frag (src/render/post_pass.cpp, sky) ----
#define VARY_SCREEN_UV 0
#define U_POST_EXPOSURE 0             // float
#define TEX_POST_HDR 0
#define U_SKY_INVERSE_VIEW_PROJECTION 1 // mat4
#define TEX_SKY_ENVIRONMENT 0
#define TEX_POST_BLOOM 1
#define U_POST_TIME 1          // float: the frame's time (the grain's seed)
// bloom.frag (src/render/bloom_pass.cpp)
#define TEX_BLOOM_SOURCE 0     // the level filtered
#define TEX_BLOOM_DETAIL 1     // going up: the down chain's level mixed in
#define U_BLOOM_UP 0           // float: 0 down (-1 the first, 4x step), else going up the weight of the coarser level
// fxaa.frag (src/render/aa_pass.cpp)
#define TEX_AA_SOURCE 0        // display-encoded colour, luma in alpha
// value_check.comp (src/render/value_check_pass.cpp, builds with INTRO_DIAGNOSTICS)
#define IMG_CHECK 0            // rgba16f image scanned and marked
#define BUF_CHECK 0            // storage buffer: counts of NaN, Inf, negative, huge

// ---- IBL compute programs (src/precompute/ibl.cpp) ---------------------------------------------
#define IMG_IBL_OUT 0          // image unit every IBL program writes
#define TEX_IBL_ENVIRONMENT 0  // the environment cube irradiance and prefilter read
#define U_IRRADIANCE_LOD 0     // float: environment mip sampled
#define U_IRRADIANCE_PHI_STEPS 1   // int
#define U_IRRADIANCE_THETA_STEPS 2 // int
#define U_PREFILTER_ROUGHNESS 0 // float
#define U_PREFILTER_SAMPLES 1  // int
#define U_PREFILTER_ENVIRONMENT_SIZE 2 // float
#define U_BRDF_LUT_SAMPLES 0   // int

// ---- the overlay: overlay.vert + overlay_text.frag / overlay.frag (src/render/overlay_pass.cpp)
// Text and the robot's view frame over the tone-mapped picture. The font's geometry is shared
// with its generator (src/content/font.h).
#define LAYOUT_FONT_ADVANCE 6        // glyph units from one glyph to the next
#define LAYOUT_FONT_UNITS 8          // a glyph's distance layer spans x -2..6, y -1..7 units
#define LAYOUT_FONT_RANGE 2.0        // units a distance byte of 255 stands for
#define LAYOUT_OVERLAY_TEXT_VEC4 10  // u_text: 40 glyph layers, four per vec4
#define VARY_OVERLAY_LOCAL 0
#define U_OVERLAY_RECT 0     // vec4: box position (NDC) of local (0, 0); NDC per local unit
#define U_OVERLAY_EXTENT 1   // vec4: the quad in local units: x0 y0 x1 y1
#define U_OVERLAY_STYLE 2    // vec4 (text): stroke half width, shadow, alpha, units per pixel
#define U_OVERLAY_COLOR 3    // vec4 (text): rgb
#define U_OVERLAY_TEXT 4     // vec4[LAYOUT_OVERLAY_TEXT_VEC4] (text): 4 .. 13
#define U_OVERLAY_SCREEN 2   // vec4 (screen): hud, scan line height, flash, fade
#define U_OVERLAY_PIXELS 3   // vec2 (screen): the box's size in pixels
#define TEX_OVERLAY_FONT 0
