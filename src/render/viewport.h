// Rectangles of the framebuffer, and the 16:9 box the intro draws into.
#pragma once

struct Viewport {
    int x, y, width, height;
};

// The letterboxed ASPECT_W:ASPECT_H rectangle inside `outer` (src/config.h), centred.
Viewport letterbox(const Viewport& outer);
