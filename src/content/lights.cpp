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
    // The start in slots of LIGHT_FLICKER / 9 s: bit k of a pattern says whether the tube is lit
    // in slot k (a strike, drop-outs, a stutter, then it holds). Four rhythms, chosen by where
    // the light hangs, so that neighbours do not blink in step.
    static const unsigned short rhythm[4] = {0x1CB, 0x1AD, 0x1D3, 0x1B5};
    int slot = int((time - light.on_time) * (9 / LIGHT_FLICKER));
    if (slot >= 9) return light.intensity;
    return rhythm[int(light.position.z) & 3] >> slot & 1 ? light.intensity : 0;
}

glm::vec3 light_fixture_half(int fixture)
{
    return fixture == FIXTURE_ROOM_PANEL ? glm::vec3(0.6f, 0.05f, 0.15f)
                                         : glm::vec3(0.3f, 0.04f, 0.12f);
}

float light_emission(const Light& light, float intensity_now)
{
    glm::vec3 half = light_fixture_half(light.fixture);
    return intensity_now / (4 * half.x * half.z * LAMP_DIFFUSER_ALBEDO);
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
