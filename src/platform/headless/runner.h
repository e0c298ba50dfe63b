// The headless runner's shared parts: options, the GL session, exit codes.
#pragma once
#include "core/intro.h"
#include "scenes/scene.h"
#include "platform/headless/backend.h"
#include <signal.h>
#include <string>
#include <vector>

// Exit codes, as README documents them.
enum ExitCode { EXIT_OK = 0, EXIT_FAILED = 1, EXIT_USAGE = 2, EXIT_NO_CONTEXT = 3 };

struct Options {
    Backend backend = Backend::egl;
    const Scene* scene = SCENES[0]; // the intro
    bool gl_debug = false;          // --gl-debug: GL errors and performance warnings fail the run
    int width = 0, height = 0;
    bool has_size = false;
    std::vector<float> times;
    std::string out;
    int frames = 60;
    float fps = 0;
    float from = -1, to = -1;
    std::vector<std::string> positional;
};

// Parses argv[first..] accepting only the options named in `allowed` (e.g. "--size --out").
// On error prints one line to stderr and returns false.
bool parse_options(int argc, char** argv, int first, const char* allowed, Options& options);

// Prints "intro-headless: message" and returns EXIT_USAGE.
int usage_error(const std::string& message);

// Creates the back end's context and runs the intro's precalc; `progress` may be null.
// Returns EXIT_OK, or EXIT_NO_CONTEXT / EXIT_FAILED after printing why.
int start_session(const Options& options, ProgressFn progress, void* user);
void end_session(const Options& options);

// Set by a command's signal handler (video): start_session then reports an interruption, not
// a failed precalc.
extern volatile sig_atomic_t runner_interrupted;

// Renders instant `time` into an offscreen RGB8 image, rows top-down. False when GL ran out of
// memory (the image is then not the frame).
bool render_rgb(float time, int width, int height, std::vector<unsigned char>& rgb);

// Checks that `dir` is a writable folder (creating it if missing).
bool ensure_output_dir(const std::string& dir, std::string& error);
// A run that fails removes the folder ensure_output_dir created, if it is still empty.
void remove_created_output_dir();

int command_render(int argc, char** argv);
int command_bench(int argc, char** argv);
int command_info(int argc, char** argv);
int command_dump(int argc, char** argv);
int command_video(int argc, char** argv);
int command_audio(int argc, char** argv);
int command_check(int argc, char** argv);

// The soundtrack's frames as a 16-bit stereo WAV (audio.cpp); false with `error` set.
bool write_wav(const std::string& path, const short* pcm, int frames, std::string& error);
int song_frame(double seconds); // seconds to the song's frame (rounded)
