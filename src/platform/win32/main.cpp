// The Win32 platform: window, WGL 4.6 core context, the main loop, and (in intro-test.exe only)
// the offscreen capture. Entry point without a C runtime: `entry`, linked with -e _entry@0.
#include <windows.h>
#include "config.h"
#include "core/intro.h"
#include "gl/gl_api.h"
#include "core/log.h"
#include "gl/gl_util.h"
#include "platform/win32/sound.h"
#include "scenes/scene.h"

// From WGL_ARB_create_context / _profile (wglext.h is not needed for four constants).
#define WGL_CONTEXT_MAJOR_VERSION_ARB    0x2091
#define WGL_CONTEXT_MINOR_VERSION_ARB    0x2092
#define WGL_CONTEXT_PROFILE_MASK_ARB     0x9126
#define WGL_CONTEXT_CORE_PROFILE_BIT_ARB 0x0001
typedef HGLRC(WINAPI* CreateContextAttribsFn)(HDC, HGLRC, const int*);

// Hybrid-GPU laptops: the NVIDIA and AMD drivers look for these exports in the process's exe
// and, finding them non-zero, run it on the discrete GPU instead of the integrated one
// (NVIDIA's "Optimus rendering policies", AMD's PowerXpress). The packer carries them into the
// packed exe's export directory with their values (tools/pack/README.md, "Exports").
extern "C" {
__declspec(dllexport) DWORD NvOptimusEnablement = 1;
__declspec(dllexport) DWORD AmdPowerXpressRequestHighPerformance = 1;
}

static HMODULE opengl32;
static HWND window;
static HDC dc;
static HGLRC context;
static Viewport screen;

// Every way out: the sound stopped at once, the GL context released and deleted and the
// window's DC given back before ExitProcess, since some drivers crash or hang when a process
// exits with a context current (a "stopped working" dialog left on the compo screen). The
// window itself goes with the process: DestroyWindow first added 2 s to every quit under Wine
// and nothing a driver needs.
[[noreturn]] static void quit(UINT code)
{
    sound_stop();
    wglMakeCurrent(0, 0);
    if (context) wglDeleteContext(context);
    if (dc) ReleaseDC(window, dc);
    ExitProcess(code);
}

[[noreturn]] static void fail(const char* text)
{
    ShowCursor(TRUE);
    MessageBoxA(0, text, "intro", MB_OK | MB_ICONERROR);
    quit(1);
}

// wglGetProcAddress knows only what is newer than GL 1.1 and returns 0, 1, 2, 3 or -1 when it
// does not; the GL 1.1 functions are plain exports of opengl32.dll.
static void* load_gl(const char* name)
{
    void* p = (void*)wglGetProcAddress(name);
    if ((size_t)p + 1 < 5) p = (void*)GetProcAddress(opengl32, name);
    return p;
}

static LRESULT CALLBACK window_proc(HWND w, UINT message, WPARAM wp, LPARAM lp)
{
    // Escape, Alt-F4 (DefWindowProc turns it into SC_CLOSE, then WM_CLOSE) or closing the
    // window quits at any moment, precalc included, with exit code 0.
    if (message == WM_CLOSE || (message == WM_KEYDOWN && wp == VK_ESCAPE)) quit(0);
    // No screensaver and no monitor power-off while the intro plays.
    if (message == WM_SYSCOMMAND &&
        ((wp & 0xFFF0) == SC_SCREENSAVE || (wp & 0xFFF0) == SC_MONITORPOWER))
        return 0;
    return DefWindowProcA(w, message, wp, lp);
}

static void pump_messages()
{
    MSG msg;
    while (PeekMessageA(&msg, 0, 0, 0, PM_REMOVE)) DispatchMessageA(&msg);
}

static bool draw_progress(int, float fraction, void*)
{
    pump_messages();
    intro::draw_loading_bar(fraction, screen);
    SwapBuffers(dc);
    return true;
}

static void create_window(bool windowed, bool visible)
{
    WNDCLASSA wc = {};
    wc.style = CS_OWNDC; // one DC for the window's life: what WGL expects of a GL window
    wc.lpfnWndProc = window_proc;
    wc.lpszClassName = "intro";
    RegisterClassA(&wc);
    DWORD style = windowed ? WS_OVERLAPPEDWINDOW : WS_POPUP;
    RECT r = {0, 0, WINDOWED_WIDTH, WINDOWED_HEIGHT};
    if (!windowed) {
        r.right = GetSystemMetrics(SM_CXSCREEN);
        r.bottom = GetSystemMetrics(SM_CYSCREEN);
    }
    screen.width = r.right;
    screen.height = r.bottom;
    AdjustWindowRect(&r, style, FALSE);
    window = CreateWindowExA(0, "intro", "intro", style | (visible ? WS_VISIBLE : 0),
                             windowed ? CW_USEDEFAULT : 0, windowed ? CW_USEDEFAULT : 0,
                             r.right - r.left, r.bottom - r.top, 0, 0, 0, 0);
    dc = GetDC(window);
}

typedef BOOL(WINAPI* SwapIntervalFn)(int interval);

static void create_context()
{
    // clang-format off
    static const PIXELFORMATDESCRIPTOR pfd = {
        sizeof(PIXELFORMATDESCRIPTOR), 1, PFD_DRAW_TO_WINDOW | PFD_SUPPORT_OPENGL | PFD_DOUBLEBUFFER,
        PFD_TYPE_RGBA, 32, 0, 0, 0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 0, 24, 8,
    };
    static const int attributes[] = {
        WGL_CONTEXT_MAJOR_VERSION_ARB, 4, WGL_CONTEXT_MINOR_VERSION_ARB, 6,
        WGL_CONTEXT_PROFILE_MASK_ARB, WGL_CONTEXT_CORE_PROFILE_BIT_ARB, 0,
    };
    // clang-format on
    SetPixelFormat(dc, ChoosePixelFormat(dc, &pfd), &pfd);
    // A legacy context first: wglGetProcAddress needs one current to find the 4.6 creator.
    HGLRC legacy = wglCreateContext(dc);
    wglMakeCurrent(dc, legacy);
    opengl32 = GetModuleHandleA("opengl32.dll");
    CreateContextAttribsFn create = (CreateContextAttribsFn)load_gl("wglCreateContextAttribsARB");
    context = create ? create(dc, 0, attributes) : 0;
    if (!context || !wglMakeCurrent(dc, context) || gl_load(load_gl, 0))
        fail("This intro needs an OpenGL 4.6 core profile driver.\n"
             "Please update the graphics driver.");
    wglDeleteContext(legacy);
    // Vsync: AMD's driver leaves it off unless the application asks, and the intro would tear
    // and spin the GPU. (WGL_EXT_swap_control; without it the driver's default stays.)
    SwapIntervalFn swap_interval = (SwapIntervalFn)load_gl("wglSwapIntervalEXT");
    if (swap_interval) swap_interval(1);
}

// What the box says when intro::init fails: every program's link status is checked (the
// driver's own words go to the log where there is one, INTRO_LOG).
static const char SHADER_REJECTED[] = "The graphics driver rejected a shader.\n"
                                      "Please update the graphics driver.";

static double seconds_now()
{
    LARGE_INTEGER counter, frequency;
    QueryPerformanceCounter(&counter);
    QueryPerformanceFrequency(&frequency);
    return double(counter.QuadPart) / double(frequency.QuadPart);
}

#if INTRO_LOG
// The makers' log beside the exe (intro-test.exe -> intro-test.log): the driver's info log of a
// rejected shader, when the first frames were presented.
static HANDLE log_file;

static void log_to_file(const char* text)
{
    DWORD length = 0, written;
    while (text[length]) ++length;
    WriteFile(log_file, text, length, &written, 0);
}

static void open_log()
{
    char path[MAX_PATH + 4];
    DWORD n = GetModuleFileNameA(0, path, MAX_PATH);
    while (n && path[n - 1] != '.') --n; // "...\\intro-test." then "log"
    path[n] = 'l', path[n + 1] = 'o', path[n + 2] = 'g', path[n + 3] = 0;
    log_file = CreateFileA(path, GENERIC_WRITE, FILE_SHARE_READ, 0, CREATE_ALWAYS,
                           FILE_ATTRIBUTE_NORMAL, 0);
    log_sink = log_to_file;
}

static void log_int(int value)
{
    char text[12], *p = text + 11;
    *p = 0;
    do *--p = char('0' + value % 10);
    while (value /= 10);
    log_text(p);
}
#endif

#if INTRO_CAPTURE
// `/capture T WxH FILE.bmp`: renders instant T offscreen and writes a 24-bit BMP.
static const char* parse_number(const char* s, float* out)
{
    float value = 0, scale = 0;
    for (;; ++s) {
        if (*s >= '0' && *s <= '9') {
            value = value * 10 + (*s - '0');
            scale *= 10;
        } else if (*s == '.' && scale == 0) {
            scale = 1;
        } else {
            break;
        }
    }
    *out = scale > 0 ? value / scale : value;
    return s;
}

// A file name after blanks, quoted or ending at the next blank, into `path` (MAX_PATH chars);
// returns its length (0: none). /capture's and /wav's argument.
static int parse_path(const char* args, char* path)
{
    while (*args == ' ') ++args;
    int n = 0;
    bool quoted = *args == '"';
    for (args += quoted; *args && (quoted ? *args != '"' : *args != ' ') && n < MAX_PATH - 1;)
        path[n++] = *args++;
    path[n] = 0;
    return n;
}

// `/capture T WxH FILE.bmp [T WxH FILE.bmp ...]`: the instants after one precalc (the tests
// capture a dozen instants per start instead of paying the precalc and the song each time).
static const char* parse_capture(const char* args, float* time, int* width, int* height, char* path)
{
    float w, h;
    while (*args == ' ') ++args;
    args = parse_number(args, time);
    while (*args == ' ') ++args;
    args = parse_number(args, &w);
    if (*args++ != 'x') fail("usage: intro-test.exe /capture T WxH FILE.bmp [T WxH FILE.bmp ...]");
    args = parse_number(args, &h);
    while (*args == ' ') ++args;
    int n = parse_path(args, path);
    *width = (int)w, *height = (int)h;
    if (!n || *width <= 0 || *height <= 0 || *width > 8192 || *height > 8192)
        fail("usage: intro-test.exe /capture T WxH FILE.bmp [T WxH FILE.bmp ...]");
    args += n + (*args == '"') * 2;
    while (*args == ' ') ++args;
    return args;
}

static void capture(const char* args)
{
    create_window(true, false);
    create_context();
    if (!intro::init(*SCENES[0], 0, 0)) fail(SHADER_REJECTED);
    while (*args == ' ') ++args;
    do {
        float time;
        int width, height;
        char path[MAX_PATH];
        args = parse_capture(args, &time, &width, &height, path);
        RenderTarget target = gl_render_target(GL_RGBA8, width, height, false);
        gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        Viewport all = {0, 0, width, height};
        intro::frame(time, all);
        // BMP rows run bottom-up like GL's, padded to 4 bytes like GL_PACK_ALIGNMENT 4, in BGR.
        int stride = (width * 3 + 3) & ~3;
        DWORD pixels = stride * height;
        unsigned char* image = new unsigned char[54 + pixels];
        gl.ReadPixels(0, 0, width, height, GL_BGR, GL_UNSIGNED_BYTE, image + 54);
        BITMAPFILEHEADER* file = (BITMAPFILEHEADER*)image;
        BITMAPINFOHEADER* info = (BITMAPINFOHEADER*)(image + 14);
        RtlZeroMemory(image, 54);
        file->bfType = 'B' | ('M' << 8);
        file->bfSize = 54 + pixels;
        file->bfOffBits = 54;
        info->biSize = sizeof(BITMAPINFOHEADER);
        info->biWidth = width;
        info->biHeight = height;
        info->biPlanes = 1;
        info->biBitCount = 24;
        info->biSizeImage = pixels;
        HANDLE f = CreateFileA(path, GENERIC_WRITE, 0, 0, CREATE_ALWAYS, FILE_ATTRIBUTE_NORMAL, 0);
        DWORD written = 0;
        if (f == INVALID_HANDLE_VALUE || !WriteFile(f, image, 54 + pixels, &written, 0))
            fail("cannot write the capture file");
        CloseHandle(f);
        delete[] image;
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl_render_target_free(target);
    } while (*args && *args != '/');
    quit(0);
}
#endif

// The instant `t` into the back buffer, at the window's current size.
static void draw_frame(float t)
{
    RECT client;
    GetClientRect(window, &client);
    screen.width = client.right;
    screen.height = client.bottom;
    intro::frame(t, screen);
}

extern "C" void __stdcall entry()
{
    // First of all: a process that is not DPI-aware is told a scaled-down desktop (1536x864 for
    // 1920x1080 at 125 %) and its frame is stretched, blurred, by the compositor.
    SetProcessDPIAware();
#if INTRO_LOG
    open_log();
#endif
    // Skip the program's own name (quoted or not), then look at the switches.
    const char* args = GetCommandLineA();
    if (*args == '"') {
        for (++args; *args && *args != '"'; ++args) {}
        if (*args) ++args;
    } else {
        while (*args && *args != ' ') ++args;
    }
    bool windowed = false;
    for (const char* s = args; *s; ++s) {
        if (*s != '/') continue;
        if ((s[1] | 32) == 'w') windowed = true;
#if INTRO_CAPTURE
        if (s[1] == 'c') {
            while (*s && *s != ' ') ++s;
            capture(s);
        }
        if (s[1] == 'w' && s[2] == 'a') { // /wav FILE.wav
            char path[MAX_PATH];
            if (!parse_path(s + 4, path)) fail("usage: intro-test.exe /wav FILE.wav");
            sound_write_wav(path);
        }
#endif
    }

    create_window(windowed, true);
    ShowCursor(FALSE);
    create_context();
    if (!intro::init(*SCENES[0], draw_progress, 0)) fail(SHADER_REJECTED);
    // Warm-up: the whole frame at t = 0 once into the back buffer, at the size the loop will
    // draw, not presented, and wait for it. The precalc's compute work still queued, the frame
    // targets' allocation and the shader variants drivers compile at a program's first draw
    // are paid here, not by the opening's first second on screen.
    draw_frame(0);
    gl.Finish();

    sound_start();
    double start = seconds_now();
    float end = intro::duration();
#if INTRO_LOG
    int presented = 0;
#endif
    for (;;) {
        pump_messages();
        // The sound is the clock (the wall clock where there is no sound device).
        float t = sound_seconds(float(seconds_now() - start));
        if (t >= end) break; // plays once, no loop
        draw_frame(t);
        SwapBuffers(dc);
#if INTRO_LOG // the first frames: how long after the clock's start each was presented
        if (presented < 10) {
            log_text(presented++ ? " " : "presented ms after the clock started:");
            log_int(int((seconds_now() - start) * 1000));
            if (presented == 10) log_text("\n");
        }
#endif
    }
    quit(0);
}
