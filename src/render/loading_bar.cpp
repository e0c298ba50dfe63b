#include "render/loading_bar.h"
#include "gl/gl_api.h"

void loading_bar_draw(float fraction, const Viewport& viewport)
{
    Viewport box = letterbox(viewport);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Enable(GL_SCISSOR_TEST);
    int w = box.width * 6 / 10, h = box.height / 60 + 2;
    int x = box.x + (box.width - w) / 2, y = box.y + box.height / 2 - h / 2;
    gl.Scissor(x - 2, y - 2, w + 4, h + 4);
    gl.ClearColor(0.35f, 0.37f, 0.4f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Scissor(x, y, int(w * fraction), h);
    gl.ClearColor(0.9f, 0.55f, 0.15f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
}
