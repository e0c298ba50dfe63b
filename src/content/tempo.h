// The one tempo of picture and sound. The song (its text and src/audio) and the story
// (src/animation) are both authored on this grid: a corridor light switches on on a beat, a
// footstep lands on a beat, a camera move starts and ends on a phrase boundary. The song's
// compiler refuses a song text whose tempo differs from this one.
#pragma once

const int TEMPO_BPM = 120;   // beats per minute: a beat is 0.5 s
const int BEATS_PER_BAR = 4; // 4/4: a bar is 2 s
const int BARS_PER_PHRASE = 8;

constexpr float seconds_per_beat() { return 60.f / TEMPO_BPM; }
// The time of beat `beat` (from 0) of bar `bar` (from 0); fractions allowed (0.5 = an eighth).
constexpr float bar_time(float bar, float beat = 0) { return (bar * BEATS_PER_BAR + beat) * seconds_per_beat(); }

// The timeline is 40 bars (80 s), five phrases of 8 bars. What picture and sound do in each
// (the direction and the music follow this map; change it here, both sides follow):
//   bars  0- 7   0-16 s  opening: fade in on the feet, the camera circles the robot rising to its
//                        head; title card. Music: dark, sparse (pad, sub, no kick).
//   bars  8-15  16-32 s  into the robot's eyes, its view of the dark doorway; the corridor lights
//                        switch on one per 2 beats from bar 11.5. Music: tension rises with each
//                        lamp (arp, filter opening, risers), no full drums yet.
//   bars 16-23  32-48 s  the tilt down (bar 16-17), the walk starts on bar 18 (36 s), seen from
//                        above. Music: the full groove on bar 18 (kick, bass, hats, lead).
//   bars 24-31  48-64 s  down to the legs and around them. Music: breakdown / variation.
//   bars 32-39  64-80 s  back to the robot's view, the walk ends, credits, fade to black at 80 s.
//                        Music: the groove returns, then an outro that resolves on bar 39.
