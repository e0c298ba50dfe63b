#include "platform/headless/runner.h"
#include "core/log.h"
#include "gl/gl_util.h"
#include "platform/headless/gl_debug.h"
#include "platform/headless/output_file.h"
#include "render/viewport.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

// A decimal number as people write it: optional sign, digits, optional fraction and exponent.
// strtof alone would also take leading blanks, hex ("0x10" = 16), "nan" and "inf".
bool decimal_syntax(const char* text)
{
    const char* p = text;
    if (*p == '+' || *p == '-') ++p;
    int digits = 0;
    while (*p >= '0' && *p <= '9') ++p, ++digits;
    if (*p == '.')
        for (++p; *p >= '0' && *p <= '9'; ++p) ++digits;
    if (!digits) return false;
    if (*p == 'e' || *p == 'E') {
        ++p;
        if (*p == '+' || *p == '-') ++p;
        if (!(*p >= '0' && *p <= '9')) return false;
        while (*p >= '0' && *p <= '9') ++p;
    }
    return *p == 0;
}

// A finite number; underflow (1e-50) reads as 0, overflow is refused. -0 reads as 0 (it would
// otherwise name a file "_-0.000.png").
bool parse_float(const char* text, float& value)
{
    if (!decimal_syntax(text)) return false;
    double number = strtod(text, nullptr);
    if (!isfinite(number) || !isfinite(float(number))) return false;
    value = float(number);
    if (value == 0) value = 0;
    return true;
}

// Digits only (no sign, no blanks), at most 9 of them.
bool parse_dimension(const char*& p, long& value)
{
    const char* start = p;
    value = 0;
    while (*p >= '0' && *p <= '9' && p - start < 9) value = value * 10 + (*p++ - '0');
    return p > start && !(*p >= '0' && *p <= '9');
}

bool parse_size(const char* text, int& width, int& height)
{
    const char* p = text;
    long w = 0, h = 0;
    if (!parse_dimension(p, w) || (*p != 'x' && *p != 'X')) return false;
    ++p;
    if (!parse_dimension(p, h) || *p != 0) return false;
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
    // One line, whatever the user typed: control characters (a newline in an argument, an
    // escape sequence) are shown as \xNN.
    std::string line;
    for (unsigned char c : message) {
        char escaped[8];
        snprintf(escaped, sizeof escaped, "\\x%02X", c);
        line += c < 0x20 || c == 0x7f ? std::string(escaped) : std::string(1, char(c));
    }
    fprintf(stderr, "intro-headless: %s\n", line.c_str());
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
            // The intro draws into the 16:9 box inside the frame: a frame too thin for any
            // box would be all black bars.
            Viewport box = letterbox(Viewport{0, 0, options.width, options.height});
            if (box.width <= 0 || box.height <= 0)
                return usage_error(std::string("size ") + value +
                                   " is too thin to hold any 16:9 picture"),
                       false;
            options.has_size = true;
        } else if (option == "--time") {
            if (!parse_float(value, number))
                return usage_error(std::string("bad time '") + value +
                                   "': want seconds as a decimal number"),
                       false;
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
            if (!parse_float(value, number) || !(number > 0) || number > 1000)
                return usage_error(std::string("bad fps '") + value +
                                   "': want a rate above 0, at most 1000"),
                       false;
            options.fps = number;
        } else if (option == "--from" || option == "--to") {
            if (!parse_float(value, number))
                return usage_error("bad " + option + " '" + value +
                                   "': want seconds as a decimal number"),
                       false;
            if (number < 0 || number > intro::duration())
                return usage_error(option + " '" + value + "' is outside the timeline"), false;
            (option == "--from" ? options.from : options.to) = number;
        }
    }
    return true;
}

namespace {
std::string created_output_dir; // made by ensure_output_dir in this run
} // namespace

bool ensure_output_dir(const std::string& dir, std::string& error)
{
    if (dir.empty()) {
        error = "--out is required";
        return false;
    }
    struct stat st;
    if (stat(dir.c_str(), &st) != 0) {
        if (mkdir(dir.c_str(), 0777) != 0) {
            error = "cannot create output folder " + dir + ": " + strerror(errno);
            return false;
        }
        created_output_dir = dir;
        output_created_folder(dir);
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

void remove_created_output_dir()
{
    if (!created_output_dir.empty()) rmdir(created_output_dir.c_str()); // only if still empty
}

volatile sig_atomic_t runner_interrupted = 0;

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
        if (runner_interrupted) // the progress callback stopped it: not a failure of the precalc
            fprintf(stderr, "intro-headless: interrupted during precalc\n");
        else
            fprintf(stderr, "intro-headless: precalc failed (%s back end)\n",
                    backend_name(options.backend));
        return EXIT_FAILED;
    }
    return EXIT_OK;
}

void end_session(const Options& options) { backend_destroy(options.backend); }

bool render_rgb(float time, int width, int height, std::vector<unsigned char>& rgb)
{
    while (gl.GetError() != GL_NO_ERROR) {} // only this frame's errors count below
    RenderTarget target = gl_render_target(GL_RGBA8, width, height, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    Viewport all = {0, 0, width, height};
    intro::frame(time, all);
    rgb.resize(size_t(width) * height * 3);
    gl_read_rgb_top_down(width, height, rgb.data());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
    // A target the driver could not allocate renders nothing: say so instead of a black frame.
    return gl.GetError() != GL_OUT_OF_MEMORY;
}
