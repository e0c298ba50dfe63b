// The runner's GL debug output (src/platform/headless/gl_debug.cpp) hears the driver: a
// deliberately bad call must reach the callback and count as a problem. Without this, the
// golden tests' `--gl-debug` could pass because nothing listens.
#include "gl/gl_api.h"
#include "gl_context.h"
#include "platform/headless/gl_debug.h"
#include <gtest/gtest.h>

TEST(GlDebug, ABadCallReachesTheCallback)
{
    ASSERT_TRUE(test_gl_context());
    gl_debug_install();
    int before = gl_debug_problems();
    gl.Enable(0xDEAD); // GL_INVALID_ENUM
    EXPECT_EQ(gl_debug_problems(), before + 1);
    while (gl.GetError() != GL_NO_ERROR) {}
    gl.Disable(GL_DEBUG_OUTPUT); // the other tests run on this context without it
}
