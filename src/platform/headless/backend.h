// Headless GL contexts on Linux (Mesa llvmpipe): EGL surfaceless or OSMesa, both core 4.6.
// Each back end loads the GL table through its own GetProcAddress (see gl/gl_api.h).
#pragma once
#include <string>

enum class Backend { egl, osmesa };

// Creates a context, makes it current and fills `gl`. On failure returns false with a message.
// `debug`: a debug context where the back end can make one (EGL; OSMesa has no such flag, and
// Mesa delivers debug output to any context once GL_DEBUG_OUTPUT is enabled).
bool backend_create(Backend backend, std::string& error, bool debug = false);
void backend_destroy(Backend backend);
const char* backend_name(Backend backend);
