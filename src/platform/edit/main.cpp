// build/intro-edit: the intro's core in a window, for the people who make it. The timeline is
// scrubbed and looped, the shaders, the song and the story reload while it plays (README,
// "Editing the intro"). Linux, SDL2 for the window, input and sound; nothing here is in the exe.
#include "animation/story.h"
#include "animation/walk.h"
#include "content/font.h"
#include "content/tempo.h"
#include "core/edit.h"
#include "core/intro.h"
#include "core/log.h"
#include "gl/gl_api.h"
#include "platform/edit/shader_files.h"
#include "platform/edit/sound.h"
#include "platform/edit/story_file.h"
#include "platform/headless/image.h"
#include "scenes/scene.h"
#include <SDL.h>
#include <glm/gtc/matrix_transform.hpp>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

const int EXIT_USAGE = 2, EXIT_NO_GL = 3;
const double FRAME_STEP = 1.0 / 60; // ctrl+left/right
const float TEXT_HEIGHT = 0.026f;   // overlay lines: cap height as a share of the box

struct Options {
    std::string shaders = INTRO_SOURCE_DIR "/shaders";
    std::string song = INTRO_SOURCE_DIR "/src/audio/song/intro.song";
    std::string story = INTRO_SOURCE_DIR "/src/animation/story.txt";
    std::string shots = ".";
    std::string scene = "intro";
    int width = 1280, height = 720;
    double time = 0;
    bool paused = false;
};

// The editor's state: the clock, what the overlay shows, the free camera.
struct Editor {
    double time = 0, duration = 80;
    bool playing = true, scrubbing = false, overlay = true, loop = false;
    double loop_from = 0, loop_to = 0;
    EditFrame edit = {};
    float yaw = 0, pitch = 0; // the free camera, degrees (the story's convention)
    std::string message;      // the last reload's line
    double message_until = 0;
    double cpu_ms = 0, gpu_ms = 0;
    const Scene* scene = nullptr;
    bool quit = false;
} ed;

PFNGLGENQUERIESPROC gen_queries;
PFNGLBEGINQUERYPROC begin_query;
PFNGLENDQUERYPROC end_query;
PFNGLGETQUERYOBJECTUI64VPROC query_result;
PFNGLGETQUERYOBJECTIVPROC query_status;
PFNGLREADPIXELSPROC read_pixels;

void log_to_stderr(const char* text) { fputs(text, stderr); }

int usage(const std::string& message)
{
    fprintf(stderr, "intro-edit: %s\n", message.c_str());
    return EXIT_USAGE;
}

bool is_folder(const std::string& path)
{
    struct stat s;
    return stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

bool is_file(const std::string& path)
{
    struct stat s;
    return stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

int parse(int argc, char** argv, Options& o)
{
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--paused") {
            o.paused = true;
            continue;
        }
        if (a == "-h" || a == "--help") {
            printf("usage: intro-edit [--shaders DIR] [--song FILE.song] [--story FILE.txt] "
                   "[--size WxH] [--time T] [--paused] [--shots DIR] [--scene NAME]\n"
                   "keys: README.md, \"Editing the intro\"\n");
            exit(0);
        }
        if (i + 1 >= argc)
            return usage(a.rfind("--", 0) == 0 ? a + " needs a value" : "unknown argument " + a);
        std::string v = argv[++i];
        if (a == "--shaders") {
            if (!is_folder(v)) return usage("--shaders " + v + ": no such folder");
            o.shaders = v;
        } else if (a == "--song") {
            if (!is_file(v)) return usage("--song " + v + ": no such file");
            o.song = v;
        } else if (a == "--story") {
            if (!is_file(v)) return usage("--story " + v + ": no such file");
            o.story = v;
        } else if (a == "--shots") {
            if (!is_folder(v)) return usage("--shots " + v + ": no such folder");
            o.shots = v;
        } else if (a == "--scene") {
            if (!scene_find(v.c_str())) return usage("--scene " + v + ": no such scene");
            o.scene = v;
        } else if (a == "--size") {
            if (sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width <= 0 ||
                o.height <= 0 || o.width > 8192 || o.height > 8192)
                return usage("--size " + v + ": want WxH, each 1..8192");
        } else if (a == "--time") {
            char* end = nullptr;
            o.time = strtod(v.c_str(), &end);
            if (end == v.c_str() || *end) return usage("--time " + v + ": not a number");
        } else {
            return usage("unknown option " + a);
        }
    }
    return 0;
}

SDL_Window* window;

bool progress(int, float fraction, void*)
{
    SDL_Event e;
    while (SDL_PollEvent(&e))
        if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE))
            ed.quit = true;
    if (ed.quit) return false;
    int w, h;
    SDL_GL_GetDrawableSize(window, &w, &h);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    Viewport all = {0, 0, w, h};
    intro::draw_loading_bar(fraction, all);
    SDL_GL_SwapWindow(window);
    return true;
}

void clamp_time()
{
    if (ed.time < 0) ed.time = 0;
    if (ed.time > ed.duration) ed.time = ed.duration;
}

// The named beats around `t`: the last at or before it and the first after it.
void beat_span(double t, double& from, double& to, const char** name)
{
    const StoryBeat* beats;
    int n = story_beats(&beats);
    from = 0, to = ed.duration;
    if (name) *name = "";
    for (int i = 0; i < n; ++i) {
        if (beats[i].time <= t + 1e-4) {
            from = beats[i].time;
            if (name) *name = beats[i].name;
        } else {
            to = beats[i].time;
            break;
        }
    }
}

void jump_beat(int direction)
{
    const StoryBeat* beats;
    int n = story_beats(&beats);
    if (direction > 0) {
        for (int i = 0; i < n; ++i)
            if (beats[i].time > ed.time + 1e-4) {
                ed.time = beats[i].time;
                return;
            }
        ed.time = ed.duration;
    } else {
        for (int i = n - 1; i >= 0; --i)
            if (beats[i].time < ed.time - 1e-4) {
                ed.time = beats[i].time;
                return;
            }
        ed.time = 0;
    }
}

void message(const std::string& text, double seconds = 4)
{
    if (text.empty()) return;
    ed.message = text;
    ed.message_until = SDL_GetTicks() / 1000.0 + seconds;
}

glm::vec3 camera_forward()
{
    float y = glm::radians(ed.yaw), p = glm::radians(ed.pitch);
    return glm::vec3(-cosf(p) * sinf(y), sinf(p), -cosf(p) * cosf(y));
}

void update_free_camera_view()
{
    ed.edit.view = glm::lookAt(ed.edit.eye, ed.edit.eye + camera_forward(), glm::vec3(0, 1, 0));
}

void start_free_camera()
{
    const FrameInputs& in = intro::edit_last_inputs();
    ed.edit.eye = in.eye;
    // The view's third row is the camera's +z (backwards) in world space.
    glm::vec3 f = -glm::vec3(in.view[0][2], in.view[1][2], in.view[2][2]);
    ed.pitch = glm::degrees(asinf(glm::clamp(f.y, -1.f, 1.f)));
    ed.yaw = glm::degrees(atan2f(-f.x, -f.z));
    update_free_camera_view();
}

// The free camera as a key of story.txt: the pivot where the eye is (relative to the anchor of
// the view at this instant: story.cpp adds the robot's eye height and the anchor's z), its
// yaw, and the camera on it at distance 0 with the pitch.
void print_camera_key()
{
    if (!ed.edit.free_camera) start_free_camera(); // the story's camera as it is now
    StoryDirection d;
    story_direction(float(ed.time), d);
    const Walk& w = story_walk();
    float anchor_z = d.view == STORY_VIEW_START  ? 0
                     : d.view == STORY_VIEW_STOP ? walk_distance(w)
                                                 : walk_root_z(w, float(ed.time));
    glm::vec3 p = ed.edit.eye - rig_eye() - glm::vec3(0, 0, anchor_z);
    // The key's instant on the stream's grid (an eighth note).
    double eighths = floor(ed.time / (seconds_per_beat() * 0.5) + 0.5);
    int bar = int(eighths) / (2 * BEATS_PER_BAR);
    double beat = (eighths - bar * 2 * BEATS_PER_BAR) * 0.5;
    static const char* const VIEWS[] = {"eyes", "robot", "start", "stop"};
    printf("%d:%g key    # %.3f s, view %s%s\n", bar, beat, ed.time, VIEWS[d.view],
           d.view == STORY_VIEW_EYES ? " (the rig is not seen in the robot's eyes)" : "");
    printf("        camera_pivot  x %.3f  y %.3f  z %.3f  yaw %.1f\n", p.x, p.y, p.z, ed.yaw);
    printf("        camera        y 0  z 0  pitch %.1f\n", ed.pitch);
    fflush(stdout);
    message("camera key printed on stdout");
}

void write_shot();

void key_down(const SDL_KeyboardEvent& k)
{
    bool shift = k.keysym.mod & KMOD_SHIFT, ctrl = k.keysym.mod & KMOD_CTRL;
    double beat = seconds_per_beat();
    switch (k.keysym.sym) {
    case SDLK_ESCAPE: ed.quit = true; break;
    case SDLK_SPACE:
        if (!ed.playing && ed.time >= ed.duration) ed.time = 0;
        ed.playing = !ed.playing;
        break;
    case SDLK_LEFT: ed.time -= ctrl ? FRAME_STEP : shift ? beat : 1; break;
    case SDLK_RIGHT: ed.time += ctrl ? FRAME_STEP : shift ? beat : 1; break;
    case SDLK_HOME: ed.time = 0; break;
    case SDLK_END: ed.time = ed.duration; break;
    case SDLK_LEFTBRACKET: jump_beat(-1); break;
    case SDLK_RIGHTBRACKET: jump_beat(1); break;
    case SDLK_l:
        ed.loop = !ed.loop;
        if (ed.loop) beat_span(ed.time, ed.loop_from, ed.loop_to, nullptr);
        break;
    case SDLK_TAB: ed.overlay = !ed.overlay; break;
    case SDLK_p: write_shot(); break;
    case SDLK_f:
        ed.edit.free_camera = !ed.edit.free_camera;
        if (ed.edit.free_camera) start_free_camera();
        break;
    case SDLK_c: print_camera_key(); break;
    case SDLK_1: ed.edit.passes_off ^= PASS_OFF_SHADOWS; break;
    case SDLK_2: ed.edit.passes_off ^= PASS_OFF_AO; break;
    case SDLK_3: ed.edit.passes_off ^= PASS_OFF_BLOOM; break;
    case SDLK_4: ed.edit.passes_off ^= PASS_OFF_AA; break;
    default: break;
    }
    clamp_time();
}

// The timeline bar along the bottom of the picture's box, in window pixels (y down).
SDL_Rect timeline_rect()
{
    Viewport box = intro::edit_box();
    int w, h, dw, dh;
    SDL_GetWindowSize(window, &w, &h);
    SDL_GL_GetDrawableSize(window, &dw, &dh);
    float sx = float(w) / dw, sy = float(h) / dh;
    int bar = box.height / 24 > 8 ? box.height / 24 : 8;
    SDL_Rect r = {int(box.x * sx), int((dh - box.y - bar) * sy), int(box.width * sx),
                  int(bar * sy)};
    return r;
}

void scrub_to(int x)
{
    SDL_Rect r = timeline_rect();
    ed.time = double(x - r.x) / (r.w > 1 ? r.w : 1) * ed.duration;
    clamp_time();
}

void mouse(const SDL_Event& e)
{
    if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT && ed.overlay) {
        SDL_Rect r = timeline_rect();
        if (e.button.y >= r.y - r.h && e.button.x >= r.x && e.button.x < r.x + r.w) {
            ed.scrubbing = true;
            scrub_to(e.button.x);
        }
    } else if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) {
        ed.scrubbing = false;
    } else if (e.type == SDL_MOUSEMOTION) {
        if (ed.scrubbing) {
            scrub_to(e.motion.x);
        } else if (ed.edit.free_camera &&
                   (e.motion.state & (SDL_BUTTON_LMASK | SDL_BUTTON_RMASK))) {
            ed.yaw -= e.motion.xrel * 0.25f;
            ed.pitch = glm::clamp(ed.pitch - e.motion.yrel * 0.25f, -89.f, 89.f);
        }
    }
}

void move_free_camera(double dt)
{
    if (!ed.edit.free_camera) return;
    const Uint8* keys = SDL_GetKeyboardState(nullptr);
    glm::vec3 f = camera_forward(), right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    glm::vec3 move(0);
    if (keys[SDL_SCANCODE_W]) move += f;
    if (keys[SDL_SCANCODE_S]) move -= f;
    if (keys[SDL_SCANCODE_D]) move += right;
    if (keys[SDL_SCANCODE_A]) move -= right;
    if (keys[SDL_SCANCODE_E]) move.y += 1;
    if (keys[SDL_SCANCODE_Q]) move.y -= 1;
    float speed = (keys[SDL_SCANCODE_LSHIFT] || keys[SDL_SCANCODE_RSHIFT]) ? 6.f : 1.5f; // m/s
    ed.edit.eye += move * float(speed * dt);
    update_free_camera_view();
}

// Renders one frame of the core into the window (the overlay after it when shown).
void draw_core(int w, int h)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    Viewport all = {0, 0, w, h};
    intro::edit_set(&ed.edit);
    intro::frame(float(ed.time), all);
}

void write_shot()
{
    int w, h;
    SDL_GL_GetDrawableSize(window, &w, &h);
    draw_core(w, h); // the picture without the overlay
    Viewport box = intro::edit_box();
    std::vector<unsigned char> rgb(size_t(box.width) * box.height * 3), flipped(rgb.size());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    read_pixels(box.x, box.y, box.width, box.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    size_t row = size_t(box.width) * 3;
    for (int y = 0; y < box.height; ++y)
        memcpy(&flipped[y * row], &rgb[(box.height - 1 - y) * row], row);
    char name[256];
    // The runner's naming (intro-headless render): <scene>_<backend>_<W>x<H>_<T>.png.
    snprintf(name, sizeof name, "%s/%s_edit_%dx%d_%.3f.png", "", ed.scene->name, box.width,
             box.height, ed.time);
    std::string path =
        std::string(getenv("INTRO_EDIT_SHOTS") ? getenv("INTRO_EDIT_SHOTS") : ".") + name;
    std::string error;
    if (write_png(path, box.width, box.height, flipped.data(), error)) {
        fprintf(stderr, "intro-edit: wrote %s\n", path.c_str());
        message("wrote " + path.substr(path.rfind('/') + 1));
    } else {
        fprintf(stderr, "intro-edit: %s\n", error.c_str());
        message(error);
    }
}

// ---- the overlay: text lines through the overlay pass, the timeline bar by scissored clears ---
void fill(int x, int y, int w, int h, float r, float g, float b)
{
    gl.Scissor(x, y, w > 0 ? w : 1, h > 0 ? h : 1);
    gl.ClearColor(r, g, b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
}

void draw_timeline()
{
    Viewport box = intro::edit_box();
    int bar = box.height / 24 > 8 ? box.height / 24 : 8;
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Enable(GL_SCISSOR_TEST);
    auto x_of = [&](double t) { return box.x + int(t / ed.duration * box.width); };
    fill(box.x, box.y, box.width, bar, 0.05f, 0.06f, 0.07f);
    if (ed.loop)
        fill(x_of(ed.loop_from), box.y, x_of(ed.loop_to) - x_of(ed.loop_from), bar, 0.15f, 0.3f,
             0.15f);
    fill(box.x, box.y + bar / 2 - 1, x_of(ed.time) - box.x, 2, 0.35f, 0.6f, 0.7f);
    int bars = int(ed.duration / (seconds_per_beat() * BEATS_PER_BAR) + 0.5);
    for (int i = 0; i <= bars; ++i) // every bar: a short dim tick
        fill(x_of(i * seconds_per_beat() * BEATS_PER_BAR), box.y, 1, bar / 3, 0.4f, 0.4f, 0.4f);
    const StoryBeat* beats;
    int n = story_beats(&beats);
    for (int i = 0; i < n; ++i) // the named beats: full height, warm
        fill(x_of(beats[i].time), box.y, 2, bar, 1.f, 0.75f, 0.3f);
    fill(x_of(ed.time) - 1, box.y, 3, bar + 4, 1, 1, 1); // the playhead
    gl.Disable(GL_SCISSOR_TEST);
}

void add_line(std::vector<OverlayText>& lines, const std::string& text, int style)
{
    OverlayText t = {};
    t.x = 0.02f;
    t.y = 0.95f - lines.size() * TEXT_HEIGHT * 1.6f;
    t.height = TEXT_HEIGHT;
    t.alpha = 1;
    t.style = style;
    for (char c : text) {
        if (t.length == OVERLAY_TEXT_CHARS) break;
        t.chars[t.length++] = c == '_' ? '-' : c; // the font has no underscore
    }
    lines.push_back(t);
}

void draw_overlay()
{
    double beats = ed.time / seconds_per_beat();
    int bar = int(beats) / BEATS_PER_BAR;
    double beat = beats - bar * BEATS_PER_BAR;
    double from, to;
    const char* name;
    beat_span(ed.time, from, to, &name);
    char text[128];
    std::vector<OverlayText> lines;
    snprintf(text, sizeof text, "%6.3f S  %d:%.2f  %s", ed.time, bar, beat, name);
    add_line(lines, text, OVERLAY_STYLE_HUD);
    snprintf(text, sizeof text, "CPU %.1f MS  GPU %.1f MS", ed.cpu_ms, ed.gpu_ms);
    add_line(lines, text, OVERLAY_STYLE_HUD);
    snprintf(text, sizeof text, "%s  %s%s%s%s", ed.scene->name,
             ed.scrubbing ? "SCRUB"
             : ed.playing ? "PLAY"
                          : "PAUSE",
             ed.loop ? "  LOOP" : "", ed.edit.free_camera ? "  FREE CAM" : "",
             sound_rendering() ? "  SONG..." : "");
    add_line(lines, text, OVERLAY_STYLE_HUD);
    if (ed.edit.passes_off) {
        unsigned off = ed.edit.passes_off;
        snprintf(text, sizeof text, "OFF:%s%s%s%s", off & PASS_OFF_SHADOWS ? " SHADOWS" : "",
                 off & PASS_OFF_AO ? " AO" : "", off & PASS_OFF_BLOOM ? " BLOOM" : "",
                 off & PASS_OFF_AA ? " AA" : "");
        add_line(lines, text, OVERLAY_STYLE_HUD);
    }
    const std::string& error = shader_files_error();
    for (size_t at = 0; !error.empty() && at < error.size() && lines.size() < OVERLAY_TEXT_MAX - 1;
         at += OVERLAY_TEXT_CHARS)
        add_line(lines, error.substr(at, OVERLAY_TEXT_CHARS), OVERLAY_STYLE_TITLE);
    if (!ed.message.empty() && SDL_GetTicks() / 1000.0 < ed.message_until &&
        lines.size() < OVERLAY_TEXT_MAX)
        add_line(lines, ed.message, OVERLAY_STYLE_CARD);
    // A dark panel behind the lines: they stay legible over the picture and the story's own
    // text (the robot's view HUD sits in the same corner).
    Viewport box = intro::edit_box();
    size_t longest = 0;
    for (const OverlayText& t : lines) longest = t.length > int(longest) ? t.length : longest;
    float cap = TEXT_HEIGHT * box.height, advance = cap * FONT_ADVANCE / FONT_HEIGHT;
    int top = box.y + int((lines[0].y + TEXT_HEIGHT * 1.5f) * box.height);
    int bottom = box.y + int((lines.back().y - TEXT_HEIGHT * 0.6f) * box.height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Enable(GL_SCISSOR_TEST);
    fill(box.x, bottom, int(0.035f * box.width + longest * advance), top - bottom, 0.02f, 0.025f,
         0.03f);
    gl.Disable(GL_SCISSOR_TEST);
    intro::edit_draw_text(lines.data(), int(lines.size()));
    draw_timeline();
}

void load_host_entry_points()
{
    gen_queries = (PFNGLGENQUERIESPROC)SDL_GL_GetProcAddress("glGenQueries");
    begin_query = (PFNGLBEGINQUERYPROC)SDL_GL_GetProcAddress("glBeginQuery");
    end_query = (PFNGLENDQUERYPROC)SDL_GL_GetProcAddress("glEndQuery");
    query_result = (PFNGLGETQUERYOBJECTUI64VPROC)SDL_GL_GetProcAddress("glGetQueryObjectui64v");
    query_status = (PFNGLGETQUERYOBJECTIVPROC)SDL_GL_GetProcAddress("glGetQueryObjectiv");
    read_pixels = (PFNGLREADPIXELSPROC)SDL_GL_GetProcAddress("glReadPixels");
}

void* sdl_loader(const char* name) { return SDL_GL_GetProcAddress(name); }

} // namespace

int main(int argc, char** argv)
{
    Options o;
    if (int bad = parse(argc, argv, o)) return bad;
    setenv("MESA_GL_VERSION_OVERRIDE", "4.6", 0); // llvmpipe says 4.5; the intro asks for 4.6
    setenv("MESA_GLSL_VERSION_OVERRIDE", "460", 0);
    log_sink = log_to_stderr;
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0) {
        fprintf(stderr, "intro-edit: no window: %s\n", SDL_GetError());
        return EXIT_NO_GL;
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 4);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 6);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    window = SDL_CreateWindow("intro-edit", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width,
                              o.height,
                              SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    SDL_GLContext context = window ? SDL_GL_CreateContext(window) : nullptr;
    const char* missing = nullptr;
    if (!context || gl_load(sdl_loader, &missing)) {
        fprintf(stderr, "intro-edit: no OpenGL 4.6 core context: %s\n",
                context ? (std::string("gl") + missing + " missing").c_str() : SDL_GetError());
        SDL_Quit();
        return EXIT_NO_GL;
    }
    SDL_GL_SetSwapInterval(1);
    load_host_entry_points();
    setenv("INTRO_EDIT_SHOTS", o.shots.c_str(), 1);
    shader_files_set_folder(o.shaders);
    ed.scene = scene_find(o.scene.c_str());
    if (!intro::init(*ed.scene, progress, nullptr)) {
        bool aborted = ed.quit;
        if (!aborted) fprintf(stderr, "intro-edit: precalc failed (see above)\n");
        SDL_GL_DeleteContext(context);
        SDL_Quit();
        return aborted ? 0 : 1;
    }
    story_file_watch(o.story);
    ed.duration = intro::duration();
    ed.time = o.time;
    ed.playing = !o.paused;
    clamp_time();
    if (!sound_open(o.song)) fprintf(stderr, "intro-edit: no sound: %s\n", SDL_GetError());
    unsigned queries[2] = {};
    gen_queries(2, queries);
    bool query_pending[2] = {};
    int frame = 0;
    Uint64 last = SDL_GetPerformanceCounter();
    double next_poll = 0;
    bool shown_reload = false;
    fprintf(stderr, "intro-edit: ready (%s)\n", o.shaders.c_str());
    while (!ed.quit) {
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            if (e.type == SDL_QUIT)
                ed.quit = true;
            else if (e.type == SDL_KEYDOWN)
                key_down(e.key);
            else
                mouse(e);
        }
        Uint64 now = SDL_GetPerformanceCounter();
        double dt = double(now - last) / SDL_GetPerformanceFrequency();
        last = now;
        move_free_camera(dt < 1 ? dt : 1); // metres per second of the wall clock, slow frames too
        if (dt > 0.25) dt = 0.25;          // a stall (a reload) is no jump in the timeline
        if (ed.playing && !ed.scrubbing) {
            ed.time += dt;
            if (ed.loop && (ed.time >= ed.loop_to || ed.time < ed.loop_from))
                ed.time = ed.loop_from;
            if (ed.time >= ed.duration) ed.time = ed.duration, ed.playing = false;
        }
        double wall = SDL_GetTicks() / 1000.0;
        if (wall >= next_poll) { // files: ten looks a second (a reload within 0.5 s of a save)
            next_poll = wall + 0.1;
            if (shader_files_poll()) shown_reload = true;
            message(sound_poll());
            message(story_file_poll());
            ed.duration = intro::duration();
        }
        sound_follow(ed.time, ed.playing && !ed.scrubbing);

        int w, h;
        SDL_GL_GetDrawableSize(window, &w, &h);
        int q = frame & 1;
        if (query_pending[q]) { // the GPU time of the frame before last (no stall waiting)
            GLuint64 ns = 0;
            query_result(queries[q], GL_QUERY_RESULT, &ns);
            ed.gpu_ms = ns * 1e-6;
        }
        Uint64 t0 = SDL_GetPerformanceCounter();
        begin_query(GL_TIME_ELAPSED, queries[q]);
        draw_core(w, h);
        end_query(GL_TIME_ELAPSED);
        query_pending[q] = true;
        ed.cpu_ms = double(SDL_GetPerformanceCounter() - t0) / SDL_GetPerformanceFrequency() * 1e3;
        if (ed.overlay) draw_overlay();
        SDL_GL_SwapWindow(window);
        ++frame;
        if (shown_reload) { // the save-to-screen latency: the note's figure
            shown_reload = false;
            gl.Finish();
            fprintf(stderr,
                    "intro-edit: the first frame with the reloaded shaders was on screen %.0f ms "
                    "after the save\n",
                    shader_files_seconds_since_save() * 1e3);
        }
    }
    sound_close();
    story_file_close();
    SDL_GL_DeleteContext(context);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return 0;
}
