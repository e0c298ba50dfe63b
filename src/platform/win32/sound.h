// The exe's sound (sound.cpp): the soundtrack rendered at precalc, played by waveOut from one
// buffer; its position is the intro's clock, so the picture follows the sound and never drifts.
#pragma once
#include "config.h"

// Starts playing the rendered soundtrack from its beginning; without an audio device the
// intro runs silently on the wall clock.
void sound_start();
// The clock in seconds: the device's position in samples, or `wall` (seconds since
// sound_start, from the caller's wall clock) where there is no device or it has stalled.
float sound_seconds(float wall);
// Stops the sound at once (Escape, closing the window).
void sound_stop();

#if INTRO_CAPTURE
// `/wav FILE.wav` (path: the file name after "/wav"): renders the song as the exe does, writes it as a
// 16-bit stereo WAV, prints the render time on stdout and exits (code 0, or 1 when the file
// cannot be written).
[[noreturn]] void sound_write_wav(const char* path);
#endif
