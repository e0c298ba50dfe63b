// Everything one frame needs: a scene evaluates it for an instant (src/scenes), the passes read
// it (src/render). Plain data: no pass asks the story or the scene anything else.
#pragma once
#include "animation/rig.h"
#include "content/lights.h"
#include <glm/glm.hpp>

// ---- direction (issue 14): a line of text the overlay draws (src/render/overlay_pass) -------
const int OVERLAY_TEXT_MAX = 8;    // lines per frame
const int OVERLAY_TEXT_CHARS = 40; // == LAYOUT_OVERLAY_TEXT_VEC4 * 4 (shaders/layout.glsl)
enum OverlayStyle { OVERLAY_STYLE_TITLE, OVERLAY_STYLE_CARD, OVERLAY_STYLE_HUD };
struct OverlayText {
    float x, y;   // where the first glyph's baseline starts, in the box: 0..1, y up
    float height; // cap height as a share of the box's height
    float alpha;
    int style;  // OverlayStyle: colour and stroke weight
    int length; // characters in `chars` (no terminator needed)
    char chars[OVERLAY_TEXT_CHARS];
};

struct FrameInputs {
    // The camera.
    glm::vec3 eye;
    glm::mat4 view; // world to camera
    float fov_y;    // radians
    float near_plane, far_plane;
    // The robot's skeleton: skinning matrices (world from bind) for the skinned drawables.
    glm::mat4 joints[JOINT_COUNT];
    // Point lights: xyz = position, w = intensity now; light_count of them.
    glm::vec4 lights[LIGHT_MAX];
    int light_count;
    // Image based lighting: scale of each group's probe (its lights' share now, 0: none), and
    // the z where the corridor's probe takes over (huge: the room's probe only).
    float ibl[LIGHT_GROUP_COUNT];
    float probe_split;
    // Radiance scale before the tone curve.
    float exposure;

    // ---- the look (issue 13: emission, exposure per space, ...): fields added here ----------
    // The robot's visor glow, 0 (dark) to 1 (VISOR_EMISSION, content/lights.h). The intro's
    // default (scene_from_story): on while the camera is in the robot's eyes (rig_eye()),
    // fading out over the first metre away from them.
    float visor_glow;

    // ---- direction (issue 14: fades, cards, the robot's view HUD, ...): fields added here ----
    // Drawn over the tone-mapped picture (src/render/overlay_pass), in this order: the text,
    // the robot's view frame, the flash, the fade.
    float fade;     // 0: the picture .. 1: black
    float flash;    // 0 .. 1: white added on a cut
    float hud;      // 0 .. 1: the robot's view: a thin frame, a scan line, a crosshair
    float hud_scan; // the scan line's height in the box: 0 bottom .. 1 top
    int text_count; // lines of `text`
    OverlayText text[OVERLAY_TEXT_MAX];

    // ---- music (issue 12: the song's position, ...): fields added here ----------------------
    // The clock this frame shows (the sound's position in the exe), in seconds and in beats
    // (content/tempo.h; bar = beat / BEATS_PER_BAR), and the sidechain's curve: 1 at each kick,
    // falling to 0 before the next (for a picture that pulses with the kick).
    float music_time, music_beat, music_kick;

    // ---- edit mode (issue 18): passes the maker switched off (build/intro-edit only) -------
    // A set of PASS_OFF_* bits; 0 in the exe, the runner and the tests. The look's passes read
    // it so the edit mode can show what each one adds.
    unsigned passes_off;
};

// Bits of FrameInputs::passes_off.
enum PassOff { PASS_OFF_SHADOWS = 1, PASS_OFF_AO = 2, PASS_OFF_BLOOM = 4, PASS_OFF_AA = 8 };
