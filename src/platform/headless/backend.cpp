#include "platform/headless/backend.h"
#include "gl/gl_api.h"
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <vector>

namespace {

EGLDisplay egl_display = EGL_NO_DISPLAY;
EGLContext egl_context = EGL_NO_CONTEXT;
OSMesaContext osmesa_ctx;
std::vector<unsigned char> osmesa_buffer;

void* egl_loader(const char* name) { return (void*)eglGetProcAddress(name); }
void* osmesa_loader(const char* name) { return (void*)OSMesaGetProcAddress(name); }

bool load_table(GlProcLoader loader, const char* backend, std::string& error)
{
    const char* missing = nullptr;
    if (gl_load(loader, &missing)) {
        error = std::string(backend) + ": GL entry point gl" + missing + " not found";
        return false;
    }
    return true;
}

bool create_egl(std::string& error, bool debug)
{
    auto get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display) {
        error = "egl: eglGetPlatformDisplayEXT missing";
        return false;
    }
    egl_display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major, minor;
    if (egl_display == EGL_NO_DISPLAY || !eglInitialize(egl_display, &major, &minor)) {
        error = "egl: cannot initialise the surfaceless Mesa display";
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = "egl: desktop OpenGL API not available";
        return false;
    }
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(egl_display, config_attributes, &config, 1, &count) || count < 1) {
        error = "egl: no OpenGL config";
        return false;
    }
    const EGLint context_attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,
        4,
        EGL_CONTEXT_MINOR_VERSION,
        6,
        EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_CONTEXT_OPENGL_DEBUG,
        debug ? EGL_TRUE : EGL_FALSE,
        EGL_NONE,
    };
    egl_context = eglCreateContext(egl_display, config, EGL_NO_CONTEXT, context_attributes);
    if (egl_context == EGL_NO_CONTEXT) {
        char code[16];
        snprintf(code, sizeof code, "0x%04x", eglGetError());
        error = std::string("egl: cannot create an OpenGL 4.6 core context (error ") + code + ")";
        return false;
    }
    if (!eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context)) {
        error = "egl: cannot make the context current";
        return false;
    }
    return load_table(egl_loader, "egl", error);
}

bool create_osmesa(std::string& error)
{
    const int attributes[] = {
        OSMESA_FORMAT,
        OSMESA_RGBA,
        OSMESA_DEPTH_BITS,
        24,
        OSMESA_PROFILE,
        OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION,
        4,
        OSMESA_CONTEXT_MINOR_VERSION,
        6,
        0,
    };
    osmesa_ctx = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!osmesa_ctx) {
        error = "osmesa: cannot create an OpenGL 4.6 core context";
        return false;
    }
    // The intro renders into its own framebuffer objects; OSMesa's buffer is only a stand-in.
    osmesa_buffer.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(osmesa_ctx, osmesa_buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
        error = "osmesa: cannot make the context current";
        return false;
    }
    return load_table(osmesa_loader, "osmesa", error);
}

} // namespace

const char* backend_name(Backend backend) { return backend == Backend::egl ? "egl" : "osmesa"; }

bool backend_create(Backend backend, std::string& error, bool debug)
{
    // llvmpipe reports 4.5; the intro asks for 4.6. Respect a value the caller set.
    setenv("MESA_GL_VERSION_OVERRIDE", "4.6", 0);
    setenv("MESA_GLSL_VERSION_OVERRIDE", "460", 0);
    // llvmpipe compiles shaders for the CPU it runs on: with FMA where the CPU has it, with
    // AVX-512 or AVX2 and their vector widths, so the same frame differs in the last bits from
    // one machine to the next (issue 23: up to 10 levels where a threshold flips). Held to
    // SSE4.1 at 128 bits, which every x86-64 CPU of the last 15 years has, the generated code is
    // the same everywhere. GALLIUM_OVERRIDE_CPU_CAPS=native (any name Mesa does not know)
    // renders with the CPU's own features.
    if (!getenv("GALLIUM_OVERRIDE_CPU_CAPS")) {
        setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
        setenv("LP_NATIVE_VECTOR_WIDTH", "128", 0);
    }
    return backend == Backend::egl ? create_egl(error, debug) : create_osmesa(error);
}

void backend_destroy(Backend backend)
{
    if (backend == Backend::egl) {
        if (egl_display != EGL_NO_DISPLAY) {
            eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (egl_context != EGL_NO_CONTEXT) eglDestroyContext(egl_display, egl_context);
            eglTerminate(egl_display);
        }
    } else if (osmesa_ctx) {
        OSMesaDestroyContext(osmesa_ctx);
    }
}
