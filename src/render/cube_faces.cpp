#include "render/cube_faces.h"
#include <glm/gtc/matrix_transform.hpp>

// Per face: the direction through the face's centre and the directions of +s and +t.
static const signed char FACE_AXES[CUBE_FACE_COUNT][3][3] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
};

glm::mat4 cube_face_view_projection(int face, glm::vec3 point, float near_plane, float far_plane)
{
    // Camera space: x along +s, y along +t, looking down -z = the face's centre direction, so
    // that a standard 90-degree projection sends direction c + s a + t b to NDC (s, t).
    glm::mat4 view(1);
    for (int row = 0; row < 3; ++row) {
        glm::vec3 axis(FACE_AXES[face][(row + 1) % 3][0], FACE_AXES[face][(row + 1) % 3][1],
                       FACE_AXES[face][(row + 1) % 3][2]);
        if (row == 2) axis = -axis;
        for (int col = 0; col < 3; ++col) view[col][row] = axis[col];
        view[3][row] = -glm::dot(axis, point);
    }
    return glm::perspective(1.57079633f, 1.f, near_plane, far_plane) * view;
}
