// The light table: the one owner of every fact about the point lights. Content builds a fixture
// at each light, the story reads when each switches on, precompute lights each probe with its
// group, the scene program takes them (at most LIGHT_MAX, shaders/layout.glsl).
#pragma once
#include "layout.glsl"
#include <glm/glm.hpp>

// Each group has its own environment probe, lit by that group's lights alone (light transport
// is linear: a probe lit by one group at full intensity, scaled at run time by that group's
// current share of it, stays exact for that group).
enum LightGroupId { LIGHT_GROUP_ROOM, LIGHT_GROUP_CORRIDOR, LIGHT_GROUP_COUNT };
// What hangs at the light (content/room.cpp builds it).
enum LightFixture { FIXTURE_ROOM_PANEL, FIXTURE_CORRIDOR_PANEL };

const int ROOM_LIGHT_COUNT = 2;
const int CORRIDOR_LIGHT_COUNT = 10;
// Room first (behind the robot first), then the corridor near to far: the switch-on order.
const int LIGHT_COUNT = ROOM_LIGHT_COUNT + CORRIDOR_LIGHT_COUNT;
static_assert(LIGHT_COUNT <= LIGHT_MAX, "the scene program takes LIGHT_MAX lights");

struct Light {
    glm::vec3 position; // metres, world
    int group;          // LightGroupId
    int fixture;        // LightFixture
    float on_time;      // seconds: switched on here (0: on from the start)
    float intensity;    // when fully on; white (radiant intensity, W/sr-like)
};
// The table (built on first use; POD, no constructor runs).
const Light* light_table();

// A light's level at `time`: 0 before on_time, then a fluorescent tube's start over
// LIGHT_FLICKER seconds (the tube strikes and drops out a few times, each light in its own
// rhythm), then its intensity (lights on from the start are at full intensity at once).
const float LIGHT_FLICKER = 0.45f;
float light_level(const Light& light, float time);

// The fixture (content/room.cpp builds it): a diffuser box of these half extents (metres), its
// top against the ceiling above the light. Its lit face glows with the light: the emitted
// radiance is the light's intensity now spread over the diffuser's area (a Lambert panel of
// area A and radiance L has intensity L A), divided by the diffuser's albedo because the scene
// program scales emission by the albedo it samples (so the dark rim does not glow).
const float LAMP_DIFFUSER_ALBEDO = 0.75f;
glm::vec3 light_fixture_half(int fixture);
float light_emission(const Light& light, float intensity_now);
// The robot's visor when it glows fully (FrameInputs::visor_glow = 1): radiance per albedo.
const float VISOR_EMISSION = 6.f;

// The group's probe point: the room's centre and a point in the corridor's near part, 1.2 m up
// (the robot's chest; probes see the room without the robot). Surfaces blend from the room's
// probe to the corridor's over 1 m around z = LIGHT_GROUP_SPLIT_Z.
glm::vec3 light_group_probe(int group);
const float LIGHT_GROUP_SPLIT_Z = 4.f;
// Sum of the full intensities of a group's lights: what its probe was lit with.
float light_group_full_intensity(int group);
