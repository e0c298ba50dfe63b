#include "gl/gl_api.h"

GlApi gl;

// All names in one string, "Clear\0Viewport\0...": compresses far better than a pointer table
// of separate strings, and the loop below is the only code that reads it.
#define GL_API_NAME(name, type) #name "\0"
static const char gl_names[] = GL_FUNCTIONS(GL_API_NAME) GL_FUNCTIONS_HOST(GL_API_NAME);
#undef GL_API_NAME

int gl_load(GlProcLoader loader, const char** missing)
{
    void** slot = reinterpret_cast<void**>(&gl);
    int failures = 0;
    char full[64] = {'g', 'l'};
    for (const char* name = gl_names; *name; ++slot) {
        int n = 0;
        while ((full[2 + n] = name[n]) != 0) ++n;
        *slot = loader(full);
        if (!*slot) {
            if (missing && !failures) *missing = name;
            ++failures;
        }
        name += n + 1;
    }
    return failures;
}
