#include "precompute/occlusion.h"
#include "config.h"
#include "gl/gl_util.h"
#include "render/scene_pass.h"
#include "layout.glsl"
#include "shaders.h"
#include <glm/gtc/type_ptr.hpp>
#include <math.h>

#if LOOK_AO
static unsigned voxel_program;

bool occlusion_init()
{
    voxel_program = gl_program(shader_scene_vert, shader_voxel_frag);
    return voxel_program != 0;
}

glm::ivec3 occlusion_dimensions(glm::vec3 box_min, glm::vec3 box_max)
{
    return (glm::ivec3(glm::ceil((box_max - box_min) * (1 / (8 * AO_VOXEL)))) * 8);
}

void occlusion_bake(World& world)
{
    glm::vec3 lo = world.occlusion_min;
    glm::ivec3 size = occlusion_dimensions(lo, world.occlusion_max);
    if (size.x <= 0 || size.y <= 0 || size.z <= 0) return;
    unsigned volume;
    gl.CreateTextures(GL_TEXTURE_3D, 1, &volume);
    gl.TextureStorage3D(volume, AO_CONE_STEPS + 1, GL_R8, size.x, size.y, size.z);
    // (the cone samples whole mips: no blend between two)
    gl.TextureParameteri(volume, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    // (edges clamp, the default wrap repeats: the far wall must not occlude the near one)
    gl.TextureParameteri(volume, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(volume, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(volume, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    // Empty to start with: storage holds no defined texels.
    int voxels = size.x * size.y * size.z;
    unsigned char* zero = new unsigned char[voxels]();
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TextureSubImage3D(volume, 0, 0, 0, 0, size.x, size.y, size.z, GL_RED, GL_UNSIGNED_BYTE,
                         zero);
    delete[] zero;

    // Voxelise by rasterising the drawables three times, looking down each axis in turn with a
    // parallel projection a voxel per pixel: a triangle covers every voxel it passes through in
    // the view that sees it most face-on (its steepest slope there is at most one voxel per
    // pixel), and the fragment program writes the voxel at its position. Nothing is drawn: the
    // colour target only gives the framebuffer its size.
    gl.UseProgram(voxel_program);
    gl.Uniform3fv(U_VOXEL_MIN, 1, glm::value_ptr(lo));
    gl.Uniform1f(U_VOXEL_SCALE, 1 / AO_VOXEL);
    gl.BindImageTexture(IMG_VOXEL, volume, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R8);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    glm::vec3 extent = glm::vec3(size) * AO_VOXEL;
    for (int axis = 0; axis < 3; ++axis) {
        int u = (axis + 1) % 3, v = (axis + 2) % 3;
        RenderTarget target = gl_render_target(GL_R8, size[u], size[v], false);
        gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        gl.Viewport(0, 0, size[u], size[v]);
        // Clip space: x from world u, y from world v, z from world axis, the box to [-1, 1].
        glm::mat4 m(0);
        const int from[3] = {u, v, axis};
        for (int row = 0; row < 3; ++row) {
            m[from[row]][row] = 2 / extent[from[row]];
            m[3][row] = -1 - 2 * lo[from[row]] / extent[from[row]];
        }
        m[3][3] = 1;
        gl.UniformMatrix4fv(U_SCENE_VIEW_PROJECTION, 1, GL_FALSE, glm::value_ptr(m));
        for (int i = 0; i < world.drawable_count; ++i)
            if (!world.drawables[i].skinned) render_mesh(world.drawables[i].mesh, 0);
        gl_render_target_free(target);
    }
    gl.MemoryBarrier(GL_ALL_BARRIER_BITS); // the mips read what the fragments wrote
    gl.GenerateTextureMipmap(volume);
    world.occlusion = volume;
    world.occlusion_max = lo + extent; // the box as the voxels cover it
}
#else
bool occlusion_init() { return true; }
void occlusion_bake(World&) {}
glm::ivec3 occlusion_dimensions(glm::vec3, glm::vec3) { return glm::ivec3(0); }
#endif
