// The edit mode's hooks (build/intro-edit, INTRO_EDIT=1 only; nothing here exists in the exe).
// The core calls edit_program for every program it makes; the edit platform
// (src/platform/edit) defines it: it reads the stage files from disk, remembers which program
// they made and relinks that same program object when a file changes, so a pass keeps its
// program name and the core never learns that anything reloads.
#pragma once
#include "config.h"
#if INTRO_EDIT
#include "render/frame_inputs.h"
#include "render/viewport.h"

// `vertex` and `fragment` are the embedded texts (shaders.h); 0 if no program could be made
// from the files on disk nor from them.
unsigned edit_program(const char* vertex, const char* fragment);

// What the edit mode changes in a frame after the scene evaluated it.
struct EditFrame {
    bool free_camera; // eye and view replace the story's camera
    glm::vec3 eye;
    glm::mat4 view;
    unsigned passes_off; // FrameInputs::passes_off
};

namespace intro {
// Set before frame(); 0: none (the frame as the story has it).
void edit_set(const EditFrame* edit);
// The inputs the last frame() evaluated (the camera the free camera starts from and prints).
const FrameInputs& edit_last_inputs();
// Draws `count` lines of text over the last frame's box with the overlay pass, unfaded.
void edit_draw_text(const OverlayText* text, int count);
// The letterboxed box of the last frame, in the caller's framebuffer.
Viewport edit_box();
} // namespace intro
#endif
