#include "platform/headless/runner.h"
#include "core/log.h"
#include "gl/gl_util.h"
#include "platform/headless/gl_debug.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

bool parse_float(const char* text, float& value)
{
    char* end = nullptr;
    errno = 0;
    value = strtof(text, &end);
    return end != text && *end == 0 && errno == 0;
}

bool parse_size(const char* text, int& width, int& height)
{
    char* end = nullptr;
    long w = strtol(text, &end, 10);
    if (end == text || (*end != 'x' && *end != 'X')) return false;
    const char* rest = end + 1;
    long h = strtol(rest, &end, 10);
    if (end == rest || *end != 0) return false;
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) return false;
    width = int(w);
    height = int(h);
    return true;
}

bool allowed_option(const char* allowed, const std::string& option)
{
    std::string list = std::string(" ") + allowed + " ";
    return list.find(" " + option + " ") != std::string::npos;
}

void log_to_stderr(const char* text) { fputs(text, stderr); }

} // namespace

int usage_error(const std::string& message)
{
    fprintf(stderr, "intro-headless: %s\n", message.c_str());
    return EXIT_USAGE;
}

bool parse_options(int argc, char** argv, int first, const char* allowed, Options& options)
{
    for (int i = first; i < argc; ++i) {
        std::string option = argv[i];
        if (option.rfind("--", 0) != 0) {
            options.positional.push_back(option);
            continue;
        }
        if (!allowed_option(allowed, option)) {
            usage_error("unknown option " + option);
            return false;
        }
        if (option == "--gl-debug") { // a flag: no value
            options.gl_debug = true;
            continue;
        }
        if (i + 1 >= argc) {
            usage_error(option + " needs a value");
            return false;
        }
        const char* value = argv[++i];
        float number = 0;
        if (option == "--backend") {
            if (!strcmp(value, "egl"))
                options.backend = Backend::egl;
            else if (!strcmp(value, "osmesa"))
                options.backend = Backend::osmesa;
            else
                return usage_error(std::string("unknown back end '") + value + "' (egl, osmesa)"),
                       false;
        } else if (option == "--scene") {
            options.scene = scene_find(value);
            if (!options.scene) {
                std::string names;
                for (int i = 0; i < SCENE_COUNT; ++i)
                    names += std::string(i ? ", " : "") + SCENES[i]->name;
                return usage_error(std::string("unknown scene '") + value + "' (" + names + ")"),
                       false;
            }
        } else if (option == "--size") {
            if (!parse_size(value, options.width, options.height))
                return usage_error(std::string("bad size '") + value + "': want WxH, each 1..8192"),
                       false;
            options.has_size = true;
        } else if (option == "--time") {
            if (!parse_float(value, number))
                return usage_error(std::string("bad time '") + value + "'"), false;
            if (number < 0 || number > intro::duration()) {
                char text[128];
                snprintf(text, sizeof text, "time %s is outside the timeline [0, %.3f]", value,
                         intro::duration());
                return usage_error(text), false;
            }
            options.times.push_back(number);
        } else if (option == "--out") {
            options.out = value;
        } else if (option == "--frames") {
            if (!parse_float(value, number) || number < 1 || number > 100000 ||
                number != int(number))
                return usage_error(std::string("bad frame count '") + value + "'"), false;
            options.frames = int(number);
        } else if (option == "--fps") {
            if (!parse_float(value, number) || number <= 0 || number > 1000)
                return usage_error(std::string("bad fps '") + value + "': want 1..1000"), false;
            options.fps = number;
        } else if (option == "--from" || option == "--to") {
            if (!parse_float(value, number) || number < 0 || number > intro::duration())
                return usage_error(option + " '" + value + "' is outside the timeline"), false;
            (option == "--from" ? options.from : options.to) = number;
        }
    }
    return true;
}

bool ensure_output_dir(const std::string& dir, std::string& error)
{
    if (dir.empty()) {
        error = "--out is required";
        return false;
    }
    struct stat st;
    if (stat(dir.c_str(), &st) != 0 && mkdir(dir.c_str(), 0777) != 0) {
        error = "cannot create output folder " + dir + ": " + strerror(errno);
        return false;
    }
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        error = dir + " is not a folder";
        return false;
    }
    if (access(dir.c_str(), W_OK) != 0) {
        error = "output folder " + dir + " is not writable";
        return false;
    }
    return true;
}

int start_session(const Options& options, ProgressFn progress, void* user)
{
    log_sink = log_to_stderr;
    std::string error;
    if (!backend_create(options.backend, error, options.gl_debug)) {
        fprintf(stderr, "intro-headless: no GL context from the %s back end: %s\n",
                backend_name(options.backend), error.c_str());
        return EXIT_NO_CONTEXT;
    }
    if (options.gl_debug) gl_debug_install();
    if (!intro::init(*options.scene, progress, user)) {
        fprintf(stderr, "intro-headless: precalc failed (%s back end)\n",
                backend_name(options.backend));
        return EXIT_FAILED;
    }
    return EXIT_OK;
}

void end_session(const Options& options) { backend_destroy(options.backend); }

void render_rgb(float time, int width, int height, std::vector<unsigned char>& rgb)
{
    RenderTarget target = gl_render_target(GL_RGBA8, width, height, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    Viewport all = {0, 0, width, height};
    intro::frame(time, all);
    rgb.resize(size_t(width) * height * 3);
    gl_read_rgb_top_down(width, height, rgb.data());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
}
