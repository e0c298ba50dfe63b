// The six 90-degree views of a cube map seen from a point, in GL's face order (+x, -x, +y, -y,
// +z, -z): what every pass that renders into a cube (environment probes, later shadow cubes)
// draws with.
#pragma once
#include <glm/glm.hpp>

const int CUBE_FACE_COUNT = 6;
// The world-to-clip matrix of cube face `face` seen from `point` with depth range
// [near_plane, far_plane]: pixel (x, y) of the face's framebuffer lands on texel (x, y) of
// that face (GL's cube map addressing, see cube_direction in shaders/brdf.glsl).
glm::mat4 cube_face_view_projection(int face, glm::vec3 point, float near_plane, float far_plane);
