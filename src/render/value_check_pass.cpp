#include "render/value_check_pass.h"
#if INTRO_HOST_GL
#include "gl/gl_util.h"
#include "layout.glsl"
#include "shaders.h"

namespace {

unsigned program, counts;
bool enabled;

} // namespace

bool value_check_enable(bool on)
{
    if (on && !program) {
        program = gl_compute_program(shader_value_check_comp);
        gl.CreateBuffers(1, &counts);
        const unsigned zero[4] = {};
        gl.NamedBufferStorage(counts, sizeof zero, zero, GL_DYNAMIC_STORAGE_BIT);
    }
    enabled = on;
    return !on || program != 0;
}

void value_check_texture(unsigned texture, int width, int height)
{
    if (!program) { // (the tests scan without the pass being on)
        bool was = enabled;
        value_check_enable(true);
        enabled = was;
    }
    gl.UseProgram(program);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, BUF_CHECK, counts);
    gl.BindImageTexture(IMG_CHECK, texture, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    gl.DispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
    gl.MemoryBarrier(GL_ALL_BARRIER_BITS);
}

void value_check_pass(const World&, const FrameInputs&, FrameTargets& targets)
{
    if (!enabled) return;
    value_check_texture(targets.hdr.color, targets.hdr.width, targets.hdr.height);
    if (targets.bloom_up[0].color)
        value_check_texture(targets.bloom_up[0].color, targets.bloom_up[0].width,
                            targets.bloom_up[0].height);
}

ValueCounts value_check_take()
{
    ValueCounts c = {};
    if (!program) return c;
    gl.GetNamedBufferSubData(counts, 0, sizeof c, &c);
    const unsigned zero[4] = {};
    gl.NamedBufferSubData(counts, 0, sizeof zero, zero);
    return c;
}
#endif
