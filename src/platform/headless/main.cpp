// intro-headless: the intro's core on Linux without a window, through EGL or OSMesa.
#include "platform/headless/runner.h"
#include <stdio.h>
#include <string.h>
#include <new>

namespace {

struct Command {
    const char* name;
    int (*run)(int argc, char** argv);
    const char* usage;
};

const Command commands[] = {
    {"render", command_render,
     "render [--backend egl|osmesa] [--scene NAME] --size WxH --time T [--time T ...] --out DIR "
     "[--gl-debug]"},
    {"bench", command_bench, "bench [--backend egl|osmesa] [--scene NAME] --size WxH [--frames N]"},
    {"info", command_info, "info [--backend egl|osmesa] [--scene NAME]"},
    {"dump", command_dump,
     "dump brdf-lut|probe|irradiance|prefilter [--backend egl|osmesa] --out FILE.pfm|DIR"},
    {"video", command_video,
     "video [--backend egl|osmesa] [--scene NAME] --size WxH --fps N [--from T] [--to T] --out "
     "FILE.mp4"},
    {"audio", command_audio, "audio [--from T] [--to T] --out FILE.wav"},
    {"check", command_check,
     "check [--backend egl|osmesa] [--scene NAME] --size WxH [--fps N] [--from T] [--to T] "
     "[--out DIR]"},
};

void print_usage(FILE* to)
{
    fprintf(to, "usage: intro-headless COMMAND ...\n");
    for (const Command& c : commands) fprintf(to, "  intro-headless %s\n", c.usage);
    fprintf(
        to,
        "exit codes: 0 ok, 1 failure, 2 bad command line, 3 no GL context (video: or no ffmpeg)\n");
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        print_usage(stderr);
        return EXIT_USAGE;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
        print_usage(stdout);
        return EXIT_OK;
    }
    for (const Command& c : commands) {
        if (strcmp(argv[1], c.name)) continue;
        int code;
        try {
            code = c.run(argc, argv);
        } catch (const std::bad_alloc&) {
            // A size the machine cannot hold: a message, not an abort().
            fprintf(stderr, "intro-headless: out of memory (%s)\n", c.name);
            code = EXIT_FAILED;
        }
        if (code != EXIT_OK) remove_created_output_dir();
        return code;
    }
    return usage_error(std::string("unknown command '") + argv[1] + "' (try --help)");
}
