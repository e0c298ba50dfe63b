// The edit mode's shaders (src/platform/edit/shader_files.cpp): every program the core makes is
// built from the stage files on disk (includes resolved, each line mapped back to the file it
// came from) and rebuilt when one of its files changes. A program that fails keeps drawing
// with its last good build; the error goes to stderr as FILE:LINE: message and to the overlay.
#pragma once
#include <string>

// The folder the stage files are read from (shaders/ of the source tree, or --shaders DIR).
void shader_files_set_folder(const std::string& folder);
// Looks for changed files (cheap: a stat per file); rebuilds the programs that use them.
// Returns the number of programs rebuilt or refused (0: nothing changed).
int shader_files_poll();
// The last error, one line ("" once every program built): for the overlay.
const std::string& shader_files_error();
// Seconds from the last reloaded file's modification time to its program being relinked.
double shader_files_last_latency();
// Seconds from the last reloaded file's modification time until now.
double shader_files_seconds_since_save();
