// The Win32 platform: window, WGL 4.6 core context, the main loop, and (in intro-test.exe only)
// the offscreen capture. Entry point without a C runtime: `entry`, linked with -e _entry@0.
#include <windows.h>
#include "config.h"
#include "core/intro.h"
#include "gl/gl_api.h"
#include "gl/gl_util.h"
#include "scenes/scene.h"

// From WGL_ARB_create_context / _profile (wglext.h is not needed for four constants).
#define WGL_CONTEXT_MAJOR_VERSION_ARB    0x2091
#define WGL_CONTEXT_MINOR_VERSION_ARB    0x2092
#define WGL_CONTEXT_PROFILE_MASK_ARB     0x9126
#define WGL_CONTEXT_CORE_PROFILE_BIT_ARB 0x0001
typedef HGLRC(WINAPI* CreateContextAttribsFn)(HDC, HGLRC, const int*);

static HMODULE opengl32;
static HWND window;
static HDC dc;
static Viewport screen;

[[noreturn]] static void fail(const char* text)
{
    ShowCursor(TRUE);
    MessageBoxA(0, text, "intro", MB_OK | MB_ICONERROR);
    ExitProcess(1);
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
    // Escape or closing the window quits at any moment, precalc included, with exit code 0.
    if (message == WM_CLOSE || (message == WM_KEYDOWN && wp == VK_ESCAPE)) ExitProcess(0);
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

static void create_context()
{
    static const PIXELFORMATDESCRIPTOR pfd = {
        sizeof(PIXELFORMATDESCRIPTOR),
        1,
        PFD_DRAW_TO_WINDOW | PFD_SUPPORT_OPENGL | PFD_DOUBLEBUFFER,
        PFD_TYPE_RGBA,
        32,
        0,
        0,
        0,
        0,
        0,
        0,
        8,
        0,
        0,
        0,
        0,
        0,
        0,
        24,
        8,
    };
    SetPixelFormat(dc, ChoosePixelFormat(dc, &pfd), &pfd);
    // A legacy context first: wglGetProcAddress needs one current to find the 4.6 creator.
    wglMakeCurrent(dc, wglCreateContext(dc));
    opengl32 = GetModuleHandleA("opengl32.dll");
    CreateContextAttribsFn create = (CreateContextAttribsFn)load_gl("wglCreateContextAttribsARB");
    static const int attributes[] = {
        WGL_CONTEXT_MAJOR_VERSION_ARB,
        4,
        WGL_CONTEXT_MINOR_VERSION_ARB,
        6,
        WGL_CONTEXT_PROFILE_MASK_ARB,
        WGL_CONTEXT_CORE_PROFILE_BIT_ARB,
        0,
    };
    HGLRC context = create ? create(dc, 0, attributes) : 0;
    if (!context || !wglMakeCurrent(dc, context) || gl_load(load_gl, 0))
        fail("This intro needs an OpenGL 4.6 core profile driver.\n"
             "Please update the graphics driver.");
}

static double seconds_now()
{
    LARGE_INTEGER counter, frequency;
    QueryPerformanceCounter(&counter);
    QueryPerformanceFrequency(&frequency);
    return double(counter.QuadPart) / double(frequency.QuadPart);
}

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

static void capture(const char* args)
{
    float time, w, h;
    while (*args == ' ') ++args;
    args = parse_number(args, &time);
    while (*args == ' ') ++args;
    args = parse_number(args, &w);
    if (*args++ != 'x') fail("usage: intro-test.exe /capture T WxH FILE.bmp");
    args = parse_number(args, &h);
    while (*args == ' ') ++args;
    char path[MAX_PATH];
    int n = 0;
    bool quoted = *args == '"';
    for (args += quoted; *args && (quoted ? *args != '"' : *args != ' ') && n < MAX_PATH - 1;)
        path[n++] = *args++;
    path[n] = 0;
    int width = (int)w, height = (int)h;
    if (!n || width <= 0 || height <= 0 || width > 8192 || height > 8192)
        fail("usage: intro-test.exe /capture T WxH FILE.bmp");

    create_window(true, false);
    create_context();
    if (!intro::init(*SCENES[0], 0, 0)) fail("precalc failed");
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
    ExitProcess(0);
}
#endif

extern "C" void __stdcall entry()
{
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
#endif
    }

    create_window(windowed, true);
    ShowCursor(FALSE);
    create_context();
    if (!intro::init(*SCENES[0], draw_progress, 0)) fail("precalc failed");

    double start = seconds_now();
    float end = intro::duration();
    for (;;) {
        pump_messages();
        float t = float(seconds_now() - start);
        if (t >= end) break; // plays once, no loop
        RECT client;
        GetClientRect(window, &client);
        screen.width = client.right;
        screen.height = client.bottom;
        intro::frame(t, screen);
        SwapBuffers(dc);
    }
    ExitProcess(0);
}
