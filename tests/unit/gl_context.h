// For unit tests that need GL: one EGL (llvmpipe) context for the whole test binary, created on
// first use. Tests call `ASSERT_TRUE(test_gl_context())` first.
#pragma once
#include "platform/headless/backend.h"
#include <stdio.h>

inline bool test_gl_context()
{
    static int state = 0; // 0 = not tried, 1 = ok, 2 = failed
    if (!state) {
        std::string error;
        state = backend_create(Backend::egl, error) ? 1 : 2;
        if (state == 2) fprintf(stderr, "test GL context: %s\n", error.c_str());
    }
    return state == 1;
}
