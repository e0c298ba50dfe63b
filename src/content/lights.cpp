#include "content/lights.h"
#include "content/room_dimensions.h"
#include "content/tempo.h"

namespace {

// Room lights glow from the start; corridor light k switches on at CORRIDOR_ON + k * ON_STEP:
// on the beat, one per 2 beats from bar 11.5 (tempo.h's map: lamp 10 on bar 16, the tilt).
const float ROOM_INTENSITY = 5.f, CORRIDOR_INTENSITY = 12.f;
const float CORRIDOR_ON = bar_time(11, 2), ON_STEP = 2 * seconds_per_beat();
// Corridor lamps from near to far.
const float LAMP_Z0 = 7.0f, LAMP_STEP = 5.0f;

Light table[LIGHT_COUNT];
bool built;

void build()
{
    built = true;
    int n = 0;
    const float room_z[ROOM_LIGHT_COUNT] = {-1.5f, 1.5f};
    for (int i = 0; i < ROOM_LIGHT_COUNT; ++i)
        table[n++] = {glm::vec3(0, ROOM_H - 0.25f, room_z[i]), LIGHT_GROUP_ROOM, FIXTURE_ROOM_PANEL,
                      0, ROOM_INTENSITY};
    for (int i = 0; i < CORRIDOR_LIGHT_COUNT; ++i)
        table[n++] = {glm::vec3(0, CORRIDOR_H - 0.2f, LAMP_Z0 + LAMP_STEP * i),
                      LIGHT_GROUP_CORRIDOR, FIXTURE_CORRIDOR_PANEL, CORRIDOR_ON + ON_STEP * i,
                      CORRIDOR_INTENSITY};
}

} // namespace

const Light* light_table()
{
    if (!built) build();
    return table;
}

float light_level(const Light& light, float time)
{
    if (light.on_time == 0) return light.intensity;
    if (time <= light.on_time) return 0;
    float since = time - light.on_time;
    return since >= LIGHT_WARM_UP ? light.intensity : light.intensity * since / LIGHT_WARM_UP;
}

glm::vec3 light_group_probe(int group)
{
    return glm::vec3(0.f, 1.2f, group == LIGHT_GROUP_ROOM ? 0.f : 14.f);
}

float light_group_full_intensity(int group)
{
    float sum = 0;
    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i)
        if (lights[i].group == group) sum += lights[i].intensity;
    return sum;
}
