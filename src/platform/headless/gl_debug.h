// GL debug output (KHR_debug, core since 4.3) in the headless runner: every message the driver
// sends goes to stderr; errors and performance warnings are counted, and `--gl-debug` turns a
// count above zero into a failed run (the golden tests run with it).
#pragma once

// Enables synchronous debug output on the current context and installs the callback.
void gl_debug_install();
// Errors and performance warnings received so far (other messages are printed, not counted).
int gl_debug_problems();
