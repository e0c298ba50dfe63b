// Skinning on the GPU: the real scene vertex shader (generated shaders.h) run with transform
// feedback over the robot mesh; its skinned positions, normals and tangents must match the CPU
// reference (skin_point / skin_direction) at three instants of the story.
#include "animation/animation.h"
#include "animation/story.h"
#include "content/content.h"
#include "gl/gl_util.h"
#include "render/gpu_mesh.h"
#include "layout.glsl"
#include "shaders.h"
#include "gl_context.h"
#include <EGL/egl.h>
#include <gtest/gtest.h>
#include <string.h>

namespace {

const float GPU_TOLERANCE = 1e-3f;

// Transform feedback and program interface queries are not in the core's GL table: the test
// fetches them itself (EGL back end).
struct Extra {
    PFNGLTRANSFORMFEEDBACKVARYINGSPROC TransformFeedbackVaryings;
    PFNGLBEGINTRANSFORMFEEDBACKPROC BeginTransformFeedback;
    PFNGLENDTRANSFORMFEEDBACKPROC EndTransformFeedback;
    PFNGLGETPROGRAMINTERFACEIVPROC GetProgramInterfaceiv;
    PFNGLGETPROGRAMRESOURCEIVPROC GetProgramResourceiv;
    PFNGLGETPROGRAMRESOURCENAMEPROC GetProgramResourceName;
    PFNGLDELETEPROGRAMPROC DeleteProgram;
    PFNGLDELETESHADERPROC DeleteShader;
    PFNGLDELETEBUFFERSPROC DeleteBuffers;
};

bool load_extra(Extra& x)
{
#define GET(name) x.name = (decltype(x.name))eglGetProcAddress("gl" #name)
    GET(TransformFeedbackVaryings);
    GET(BeginTransformFeedback);
    GET(EndTransformFeedback);
    GET(GetProgramInterfaceiv);
    GET(GetProgramResourceiv);
    GET(GetProgramResourceName);
    GET(DeleteProgram);
    GET(DeleteShader);
    GET(DeleteBuffers);
#undef GET
    return x.TransformFeedbackVaryings && x.BeginTransformFeedback && x.EndTransformFeedback &&
           x.GetProgramInterfaceiv && x.GetProgramResourceiv && x.GetProgramResourceName;
}

bool linked(unsigned program)
{
    int ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        gl.GetProgramInfoLog(program, sizeof log, 0, log);
        fprintf(stderr, "link: %s\n", log);
    }
    return ok != 0;
}

} // namespace

TEST(AnimationGpu, VertexShaderSkinningMatchesCpu)
{
    ASSERT_TRUE(test_gl_context());
    Extra x;
    ASSERT_TRUE(load_extra(x));

    unsigned shader = gl.CreateShader(GL_VERTEX_SHADER);
    const char* source = shader_scene_vert;
    gl.ShaderSource(shader, 1, &source, 0);
    gl.CompileShader(shader);
    int ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    ASSERT_TRUE(ok);

    // The minifier may rename the outputs: find them by their explicit locations
    // (VARY_POSITION, VARY_NORMAL, VARY_TANGENT) in a vertex-only program, then capture them by
    // name.
    static_assert(VARY_POSITION == 0 && VARY_NORMAL == 1 && VARY_TANGENT == 2, "names[] order");
    unsigned probe = gl.CreateProgram();
    gl.AttachShader(probe, shader);
    gl.LinkProgram(probe);
    ASSERT_TRUE(linked(probe));
    char names[3][64] = {};
    int outputs = 0;
    x.GetProgramInterfaceiv(probe, GL_PROGRAM_OUTPUT, GL_ACTIVE_RESOURCES, &outputs);
    for (int i = 0; i < outputs; ++i) {
        GLenum property = GL_LOCATION;
        int location = -1;
        x.GetProgramResourceiv(probe, GL_PROGRAM_OUTPUT, i, 1, &property, 1, 0, &location);
        if (location >= 0 && location < 3)
            x.GetProgramResourceName(probe, GL_PROGRAM_OUTPUT, i, 64, 0, names[location]);
    }
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(names[k][0]) << "no vertex output at location " << k;
    x.DeleteProgram(probe);

    unsigned program = gl.CreateProgram();
    gl.AttachShader(program, shader);
    const char* varyings[3] = {names[0], names[1], names[2]};
    x.TransformFeedbackVaryings(program, 3, varyings, GL_INTERLEAVED_ATTRIBS);
    gl.LinkProgram(program);
    ASSERT_TRUE(linked(program));

    Mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    content_build_robot(mesh);
    ASSERT_GT(mesh.vertex_count, 100);
    GpuMesh gpu = gpu_mesh_upload(mesh);
    unsigned feedback;
    gl.CreateBuffers(1, &feedback);
    int bytes = mesh.vertex_count * 9 * int(sizeof(float));
    gl.NamedBufferStorage(feedback, bytes, 0, GL_DYNAMIC_STORAGE_BIT);
    float* captured = new float[mesh.vertex_count * 9];

    // A complete framebuffer to draw into (the context may have no default one).
    RenderTarget target = gl_render_target(GL_RGBA8, 4, 4, false);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    while (gl.GetError() != GL_NO_ERROR) {} // errors of earlier tests are not ours

    // Three instants: the raised arm of the orbit, the walk from above, the legs orbit.
    const float instants[3] = {8.f, 46.f, 57.5f};
    for (float time : instants) {
        StoryFrame frame;
        story_evaluate(time, frame);
        gl.UseProgram(program);
        glm::mat4 identity(1);
        gl.UniformMatrix4fv(U_SCENE_VIEW_PROJECTION, 1, GL_FALSE, &identity[0][0]);
        gl.Uniform1i(U_SCENE_SKINNED, 1);
        gl.UniformMatrix4fv(U_SCENE_JOINTS, JOINT_COUNT, GL_FALSE, &frame.joints[0][0][0]);
        gl.Enable(GL_RASTERIZER_DISCARD);
        gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
        gl.BindVertexArray(gpu.vertex_array);
        x.BeginTransformFeedback(GL_POINTS);
        gl.DrawArrays(GL_POINTS, 0, mesh.vertex_count);
        x.EndTransformFeedback();
        gl.Disable(GL_RASTERIZER_DISCARD);
        gl.GetNamedBufferSubData(feedback, 0, bytes, captured);
        ASSERT_EQ(gl.GetError(), (GLenum)GL_NO_ERROR);

        float worst = 0;
        for (int i = 0; i < mesh.vertex_count; ++i) {
            const Vertex& v = mesh.vertices[i];
            glm::vec3 p = skin_point(frame.joints, v.joints, v.weights, v.position);
            glm::vec3 n = skin_direction(frame.joints, v.joints, v.weights, v.normal);
            glm::vec3 t = skin_direction(frame.joints, v.joints, v.weights, v.tangent);
            const float* c = captured + 9 * i;
            float dp = glm::length(p - glm::vec3(c[0], c[1], c[2]));
            float dn = glm::length(n - glm::vec3(c[3], c[4], c[5]));
            float dt = glm::length(t - glm::vec3(c[6], c[7], c[8]));
            ASSERT_LT(dp, GPU_TOLERANCE) << "position of vertex " << i << " at " << time << " s";
            ASSERT_LT(dn, GPU_TOLERANCE) << "normal of vertex " << i << " at " << time << " s";
            ASSERT_LT(dt, GPU_TOLERANCE) << "tangent of vertex " << i << " at " << time << " s";
            worst = dp > worst ? dp : worst;
        }
        // Not the bind pose: the robot has moved (walk) or bent (the arm at 8 s).
        float moved = 0;
        for (int i = 0; i < mesh.vertex_count; ++i)
            moved +=
                glm::length(glm::vec3(captured[9 * i], captured[9 * i + 1], captured[9 * i + 2]) -
                            mesh.vertices[i].position);
        EXPECT_GT(moved / mesh.vertex_count, 0.005f) << "at " << time << " s";
        printf("t %.1f s: %d vertices, worst position difference %.2e m\n", time, mesh.vertex_count,
               worst);
    }
    delete[] captured;
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
    x.DeleteBuffers(1, &feedback);
    x.DeleteProgram(program);
    x.DeleteShader(shader);
    mesh_free(mesh);
}
