#include "render/probe_pass.h"
#include "config.h"
#include "gl/gl_util.h"
#include "render/cube_faces.h"
#include "render/scene_pass.h"

void probe_pass(const World& world, int group, unsigned cube, int size)
{
    const Light* table = light_table();
    glm::vec4 lights[LIGHT_COUNT];
    for (int i = 0; i < LIGHT_COUNT; ++i)
        lights[i] =
            glm::vec4(table[i].position, table[i].group == group ? table[i].intensity : 0.f);
    SceneLighting lighting = {lights, LIGHT_COUNT, {0, 0}, {0, 0}, 0, {0, 0}, 0};
    glm::vec3 point = light_group_probe(group);

    unsigned framebuffer;
    gl.CreateFramebuffers(1, &framebuffer);
    unsigned depth = gl_texture_2d(GL_DEPTH_COMPONENT32F, size, size, 1, false);
    gl.NamedFramebufferTexture(framebuffer, GL_DEPTH_ATTACHMENT, depth, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, size, size);
    // Half of the faces flip handedness: draw both sides, the depth test sorts them.
    gl.Disable(GL_CULL_FACE);
    for (int face = 0; face < CUBE_FACE_COUNT; ++face) {
        gl.NamedFramebufferTextureLayer(framebuffer, GL_COLOR_ATTACHMENT0, cube, 0, face);
        gl.ClearColor(0, 0, 0, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        render_scene_begin(cube_face_view_projection(face, point, PROBE_NEAR, PROBE_FAR), point,
                           world.content_materials, lighting);
        render_mesh(world.room, 0);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &framebuffer);
    gl.DeleteTextures(1, &depth);
    gl.GenerateTextureMipmap(cube);
}
