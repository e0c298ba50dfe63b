#include "platform/headless/gl_debug.h"
#include "gl/gl_api.h"
#include <stdio.h>

namespace {

int problems;

const char* type_name(GLenum type)
{
    switch (type) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
    }
}

void APIENTRY on_message(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei,
                         const GLchar* message, const void*)
{
    // Notifications (buffer placement hints and the like) are not problems and are many.
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    bool problem = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_PERFORMANCE ||
                   type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    problems += problem;
    fprintf(stderr, "intro-headless: GL debug %s (id %u): %s\n", type_name(type), id, message);
}

} // namespace

void gl_debug_install()
{
    gl.Enable(GL_DEBUG_OUTPUT);
    gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS); // the message arrives inside the call that caused it
    gl.DebugMessageCallback(on_message, nullptr);
}

int gl_debug_problems() { return problems; }
