// The edit mode's sound (src/platform/edit/sound.cpp): the rendered song through SDL's audio
// callback from the position the editor's clock gives, silent while paused or scrubbing, and the
// song re-rendered in the background when its text is saved.
#pragma once
#include <string>

// Opens the audio device (SDL_AUDIODRIVER=dummy where there is none); false: no sound at all
// (the clock runs on regardless). Plays the song the core rendered at precalc.
bool sound_open(const std::string& song_text);
void sound_close();
// Each frame: where the picture is and whether the sound should run. The callback follows
// `seconds` (it jumps there when it is more than a few milliseconds off).
void sound_follow(double seconds, bool audible);
// Looks whether the song's text changed (starting a re-render on a thread) or a re-render
// finished (the new samples replace the old at the same position). Returns a line for the
// overlay when something happened, else "".
std::string sound_poll();
// A re-render is running.
bool sound_rendering();
