#include "render/look.h"
#include "animation/rig.h"
#include "config.h"
#include "content/room_dimensions.h"
#include <math.h>

float look_exposure(glm::vec3 eye, glm::vec3 forward, float corridor_lit)
{
    // How much of the view the corridor is: all of it once the camera is past the doorway (over
    // the metre around it); from the room, the doorway's solid angle (its area A seen from
    // distance d at cosine c: A c / d^2) weighted by how squarely the camera looks at it (the
    // squared cosine), against 0.85 sr: about twice its share of the frame's 1.5 sr, since the
    // doorway is what the eye goes to, the brightest or the darkest thing in view. (Fitted on
    // the robot's view at 22 and 34 s and the look down at 38.5 s: README, "The look".)
    glm::vec3 to_door = glm::vec3(0, CORRIDOR_H / 2, ROOM_HALF) - eye;
    float d = glm::length(to_door);
    float looking = glm::max(glm::dot(forward, to_door) / d, 0.f);
    float through = 2 * CORRIDOR_HALF_W * CORRIDOR_H * glm::max(to_door.z / d, 0.f) * looking *
                    looking / (d * d * 0.85f);
    float corridor = glm::clamp(glm::max(eye.z - ROOM_HALF + 0.5f, through), 0.f, 1.f);
    float lit = glm::clamp(corridor_lit, 0.f, 1.f);
    float log_corridor = glm::mix(log2f(EXPOSURE_CORRIDOR_DARK), log2f(EXPOSURE_CORRIDOR_LIT), lit);
    return exp2f(glm::mix(log2f(EXPOSURE_ROOM), log_corridor, corridor));
}

float look_visor_glow(glm::vec3 eye, const glm::mat4* joints)
{
    glm::vec3 robot_eye = glm::vec3(joints[J_HEAD] * glm::vec4(rig_eye(), 1));
    return glm::clamp(1.f - glm::length(eye - robot_eye), 0.f, 1.f);
}
