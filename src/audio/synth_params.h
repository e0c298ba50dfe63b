// The one list of the synth's parameters: what an instrument and the song's mix are made of.
// The song compiler (tools/songc) reads this file for the parameter names, their kinds, their
// defaults and their order in the byte stream; the decoder (song.cpp) reads the same list. Add
// a parameter here and both follow. Each parameter is one byte in the stream; its kind says how
// a byte maps to a value (param_value() in song.cpp, quantise() in tools/songc):
//   WAVE    0 off, 1 sine, 2 tri, 3 saw, 4 pulse             (text: the name)
//   FILTER  0 off, 1 lp, 2 bp, 3 hp                          (text: the name)
//   TIME    seconds: 0, or 0.0005 * 2^(b / 16) (1 ms .. 31 s, 4.4 % steps)
//   LEVEL   0 .. 1 in 1/255 steps
//   PAN     -1 .. 1: (b - 128) / 127
//   SEMI    semitones -64 .. 63.5 in half semitones: (b - 128) / 2
//   CENTS   cents -128 .. 127: b - 128
//   HZ      20 * 2^(b / 24): 20 Hz .. 31 kHz in quarter tones (filter cutoff)
//   RATE    0.01 * 2^(b / 16): 0.01 .. 620 Hz (LFO)
//   DB      (b - 200) / 4: -50 .. +13.75 dB
//   COUNT   0 .. 255
//   NOTE    MIDI note number (60 = middle C, 69 = A 440 Hz)
//   BEATS   b / 16 beats (tempo-synced times)
//   TRACK   a track's index (text: its name)
#pragma once

// X(NAME, KIND, default in the text's units). An instrument: oscillators, noise, pitch, the two
// envelopes, the filter, distortion, and its channel strip on the mixer.
// clang-format off
#define INSTRUMENT_PARAMS(X)                                                                 \
    X(OSC1, WAVE, saw)        /* first oscillator's waveform */                              \
    X(OSC1_LEVEL, LEVEL, 1)                                                                  \
    X(OSC2, WAVE, off)        /* second oscillator */                                        \
    X(OSC2_SEMI, SEMI, 0)     /* its pitch against the note */                               \
    X(OSC2_CENTS, CENTS, 0)                                                                  \
    X(OSC2_LEVEL, LEVEL, 0.5)                                                                \
    X(PW, LEVEL, 0.5)         /* pulse width of both oscillators (pulse wave) */             \
    X(PWM, LEVEL, 0)          /* LFO depth on the pulse width */                             \
    X(NOISE, LEVEL, 0)        /* white noise level */                                        \
    X(NOISE_DECAY, TIME, 0)   /* its own decay, 1 % after this long (0: none) */             \
    X(UNISON, COUNT, 1)       /* voices per note */                                          \
    X(SPREAD, CENTS, 0)       /* detune between the outermost unison voices */               \
    X(WIDTH, LEVEL, 0)        /* their stereo spread */                                      \
    X(SWEEP, SEMI, 0)         /* pitch offset at note on, decaying (kick drums) */           \
    X(SWEEP_TIME, TIME, 0)    /* 1 % of the offset left after this long */                   \
    X(GLIDE, TIME, 0)         /* portamento from the previous note (mono lines) */           \
    X(VIBRATO, CENTS, 0)      /* LFO depth on the pitch */                                   \
    X(LFO_RATE, RATE, 1)                                                                     \
    X(ATTACK, TIME, 0.001)    /* amplitude envelope: linear attack ... */                    \
    X(DECAY, TIME, 0.2)       /* ... exponential decay, 1 % left after this long ... */      \
    X(SUSTAIN, LEVEL, 1)                                                                     \
    X(RELEASE, TIME, 0.05)    /* ... exponential release, 1 % left after this long */        \
    X(MOD_ATTACK, TIME, 0)    /* the modulation envelope, same shape */                      \
    X(MOD_DECAY, TIME, 0.2)                                                                  \
    X(MOD_SUSTAIN, LEVEL, 0)                                                                 \
    X(MOD_RELEASE, TIME, 0.05)                                                               \
    X(FILTER, FILTER, off)    /* state-variable filter mode */                               \
    X(CUTOFF, HZ, 20000)                                                                     \
    X(RESONANCE, LEVEL, 0)    /* 0: Butterworth (Q 0.707), towards 1: self-oscillation */    \
    X(MOD_CUTOFF, SEMI, 0)    /* modulation envelope on the cutoff */                        \
    X(LFO_CUTOFF, SEMI, 0)    /* LFO on the cutoff */                                        \
    X(KEY_TRACK, LEVEL, 0)    /* cutoff follows the note (1: fully) */                       \
    X(VEL_CUTOFF, SEMI, 0)    /* velocity 1 opens the cutoff this much */                    \
    X(DRIVE, LEVEL, 0)        /* soft-clip distortion after the filter */                    \
    X(BURSTS, COUNT, 0)       /* the amplitude restarts this many times (hand claps) */      \
    X(BURST_TIME, TIME, 0.01)                                                                \
    X(NOTE, NOTE, 60)         /* the note an `x` in a pattern plays (drums) */               \
    X(VOLUME, DB, 0)          /* channel strip: level ... */                                 \
    X(PAN, PAN, 0)                                                                           \
    X(DELAY_SEND, LEVEL, 0)   /* ... sends to the stereo delay and the reverb ... */         \
    X(REVERB_SEND, LEVEL, 0)                                                                 \
    X(DUCK, LEVEL, 0)         /* ... and how deep the kick ducks it (sidechain) */

// The song's mix: master level, the send effects, the sidechain.
#define SONG_PARAMS(X)                                                                       \
    X(MASTER, DB, 0)                                                                         \
    X(DELAY_LEFT, BEATS, 0.75)  /* delay times, tempo-synced */                              \
    X(DELAY_RIGHT, BEATS, 0.5)                                                               \
    X(DELAY_FEEDBACK, LEVEL, 0.35)                                                           \
    X(DELAY_DAMP, LEVEL, 0.3) /* one-pole low-pass in the delay's loop: 0 none */            \
    X(REVERB_TIME, TIME, 2)   /* RT60 of the reverb's tail, seconds */                       \
    X(REVERB_DAMP, LEVEL, 0.3) /* high frequencies die this much faster */                   \
    X(DUCK_SOURCE, TRACK, 0)  /* whose notes duck the others (the kick) */                   \
    X(DUCK_ATTACK, TIME, 0.005)                                                              \
    X(DUCK_RELEASE, TIME, 0.25)
// clang-format on

#define PARAM_ENUM(name, kind, value) P_##name,
enum InstrumentParam { INSTRUMENT_PARAMS(PARAM_ENUM) INSTRUMENT_PARAM_COUNT };
enum SongParam { SONG_PARAMS(PARAM_ENUM) SONG_PARAM_COUNT };
#undef PARAM_ENUM

enum ParamKind {
    K_WAVE,
    K_FILTER,
    K_TIME,
    K_LEVEL,
    K_PAN,
    K_SEMI,
    K_CENTS,
    K_HZ,
    K_RATE,
    K_DB,
    K_COUNT,
    K_NOTE,
    K_BEATS,
    K_TRACK
};
enum Wave { WAVE_OFF, WAVE_SINE, WAVE_TRI, WAVE_SAW, WAVE_PULSE };
enum FilterMode { FILTER_OFF, FILTER_LP, FILTER_BP, FILTER_HP };
