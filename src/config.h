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

// ---- presentation ----------------------------------------------------------------------------
#define ASPECT_W 16
#define ASPECT_H 9
#define WINDOWED_WIDTH 1280 // `intro.exe /w`
#define WINDOWED_HEIGHT 720
