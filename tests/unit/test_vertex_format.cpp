// The vertex formats the GPU fetches, read back from a real vertex array (the GL state
// gpu_mesh_upload set): every 8- or 16-bit attribute has 1, 2 or 4 components at a 4-byte
// aligned offset. AMD and Intel hardware has no 3-component 8/16-bit fetch format; drivers
// emulate one, on a slow path.
#include "content/mesh.h"
#include "gl/gl_util.h"
#include "gl_context.h"
#include "layout.glsl"
#include "render/gpu_mesh.h"
#include <EGL/egl.h>
#include <gtest/gtest.h>

TEST(VertexFormat, SmallAttributesHaveOneTwoOrFourComponentsAligned)
{
    ASSERT_TRUE(test_gl_context());
    auto get = (PFNGLGETVERTEXARRAYINDEXEDIVPROC)eglGetProcAddress("glGetVertexArrayIndexediv");
    ASSERT_TRUE(get);
    Mesh mesh = {};
    Vertex v = {};
    v.weights = glm::vec3(1, 0, 0);
    mesh_add_vertex(mesh, v);
    mesh_add_vertex(mesh, v);
    mesh_add_vertex(mesh, v);
    mesh_add_triangle(mesh, 0, 1, 2);
    GpuMesh gpu = gpu_mesh_upload(mesh);
    mesh_free(mesh);
    int enabled_count = 0;
    for (int i = 0; i < 16; ++i) {
        int enabled = 0, size = 0, type = 0, offset = 0;
        get(gpu.vertex_array, i, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
        if (!enabled) continue;
        ++enabled_count;
        get(gpu.vertex_array, i, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
        get(gpu.vertex_array, i, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
        get(gpu.vertex_array, i, GL_VERTEX_ATTRIB_RELATIVE_OFFSET, &offset);
        bool small = type == GL_UNSIGNED_BYTE || type == GL_BYTE || type == GL_UNSIGNED_SHORT ||
                     type == GL_SHORT || type == GL_HALF_FLOAT;
        if (small) {
            EXPECT_TRUE(size == 1 || size == 2 || size == 4)
                << "attribute " << i << ": " << size << " components of a small type";
        }
        EXPECT_EQ(offset % 4, 0) << "attribute " << i << " at offset " << offset;
    }
    EXPECT_EQ(enabled_count, ATTR_COUNT);
}
