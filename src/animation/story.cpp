// Placeholder timeline of the foundation: a camera dolly from the room into the corridor while
// the lights come on. The animation issue replaces it with the keyframed skeleton and camera rig.
#include "animation/story.h"
#include <glm/gtc/matrix_transform.hpp>
#include <string.h>

static const float DURATION = 20.f;

float story_duration() { return DURATION; }

static float smooth(float x) { return x * x * (3 - 2 * x); }

void story_evaluate(float time, StoryFrame& frame)
{
    memset(&frame, 0, sizeof frame);
    if (time < 0) time = 0;
    if (time > DURATION) time = DURATION;
    float s = smooth(time / DURATION);
    frame.eye = glm::vec3(2.5f - 2.5f * s, 1.6f, -3.f + 14.f * s);
    glm::vec3 target = glm::vec3(0, 1.2f, frame.eye.z + 4);
    frame.view = glm::lookAt(frame.eye, target, glm::vec3(0, 1, 0));
    frame.fov_y = 1.0f;
    for (int i = 0; i < LIGHT_MAX; ++i) {
        float on = time - 1.f - 1.2f * i; // one light after another
        frame.light_intensity[i] = on <= 0 ? 0 : (on > 1 ? 12.f : 12.f * on);
    }
    for (int j = 0; j < JOINT_COUNT; ++j) frame.joints[j] = glm::mat4(1);
}
