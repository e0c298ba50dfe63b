// The edit mode's story (src/platform/edit/story_file.cpp): the text the timeline is compiled
// from, watched; a save recompiles it and the timeline changes in place.
#pragma once
#include <string>

void story_file_watch(const std::string& path);
// A line for the overlay when the text changed (reloaded, or why not), else "".
std::string story_file_poll();
void story_file_close(); // waits for a recompile in flight
