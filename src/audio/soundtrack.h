// The intro's own song (src/audio/song/intro.song, compiled into the build by tools/songc):
// rendered in the background at precalc, played by the platform, read by the frame.
#pragma once

// Decodes the song and starts rendering it on worker threads, leaving `spare` processors to
// the caller (at least one thread renders); returns at once (or after the render, where no
// thread can start). Once started, later calls do nothing.
void soundtrack_start(int spare);
// Waits up to timeout_ms (< 0: until done); true once the whole song is rendered.
bool soundtrack_wait(int timeout_ms);
float soundtrack_progress(); // 0 .. 1
// The rendered song: interleaved stereo 16-bit at SAMPLE_RATE (audio/dsp.h); valid after
// soundtrack_wait returned true.
const short* soundtrack_pcm();
int soundtrack_frames();
// The sidechain's curve at `seconds` (1 at each kick, falling to 0 before the next): for
// pictures that pulse with the kick. 0 before soundtrack_start.
float soundtrack_kick(float seconds);
