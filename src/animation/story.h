// The timeline: everything that changes with time, evaluated for one instant.
// The story (thesis 3.4) is authored in src/animation/story.txt on the tempo's grid and compiled
// at build time (tools/storyc): one skeletal animation of the robot and the camera rig, the walk,
// and the direction's events (where the camera is, cuts, flashes, fades, the text cards).
// The camera circles the robot rising from its feet to its head, pushes in to its visor, cuts
// into the robot's eyes (the dark doorway), over its shoulder and through the doorway while the
// corridor lights switch on one by one, back into its eyes as it tilts down at itself; the walk
// seen from above, down to the legs and once around them, its view while it walks, before it as
// it stops; the credits, black (no loop).
#pragma once
#include <glm/glm.hpp>
#include "animation/animation.h"
#include "animation/rig.h"
#include "content/lights.h"

// Where the camera is (the story's `view`): the robot's own eyes (the head is not drawn), or the
// camera rig on an anchor: the robot's eyes riding along with the walk, or fixed where they start
// or where they stop.
enum StoryView { STORY_VIEW_EYES, STORY_VIEW_ROBOT, STORY_VIEW_START, STORY_VIEW_STOP };
enum StoryCard { STORY_CARD_NONE, STORY_CARD_TITLE, STORY_CARD_CREDITS };
// The direction's event stream (story.txt's view, flash, fade, card): kinds.
enum StoryEventKind {
    STORY_EVENT_VIEW,
    STORY_EVENT_FLASH,
    STORY_EVENT_FADE_IN,
    STORY_EVENT_FADE_OUT,
    STORY_EVENT_CARD,
    STORY_EVENT_VISOR
};

// What the direction does at an instant (the overlay draws it, src/render/overlay_pass).
struct StoryDirection {
    int view;         // StoryView
    float view_since; // seconds in the current view
    float fade;       // 0: the picture .. 1: black
    float flash;      // 0 .. 1: white over the picture, fading over a beat after a flashed cut
    float hud;        // 0 .. 1: the robot's view overlay, booting in over a beat
    int card;         // StoryCard shown (fading in or out)
    float card_alpha; // 0 .. 1
    float visor;      // 0 .. 1: how much the robot's visor glows (for the look's emission)
};

struct StoryFrame {
    glm::vec3 eye;                    // camera position
    glm::mat4 view;                   // world to camera
    float fov_y;                      // radians
    float light_intensity[LIGHT_MAX]; // the light table's lights at this instant (LIGHT_COUNT)
    glm::mat4 joints[JOINT_COUNT];    // skinning matrices: world from bind pose
    StoryDirection direction;
    float walked;  // metres the robot has walked
    float heading; // degrees: where the camera looks, 0 down the corridor, positive to the left
};

float story_duration();
// `time` is clamped to [0, story_duration()].
void story_evaluate(float time, StoryFrame& frame);
void story_direction(float time, StoryDirection& direction);

// ---- for intro-headless info, the tests and the goldens ------------------------------------
int story_keyframe_count();
// Bytes of the stored animation data: the authored keyframes and events.
int animation_data_bytes();
// The whole intro's animation (built on first use) and its pose at `time` (clamped).
const Animation& story_animation();
void story_pose(float time, JointPose* pose);

struct StoryBeat {
    const char* name;
    float time; // seconds
};
// The story's beats in time order; returns the count.
int story_beats(const StoryBeat** beats);
// The instants where the camera cuts (the view or the rig jumps), in order; returns the count.
int story_cuts(const float** times);

// The camera: looking down its local -z, y up. The rig's camera is the world matrix of J_CAMERA
// (its pivot's keyframed position is relative to the anchor the view picks); the robot's view
// looks out of its eyes, carried by the head joint.
glm::mat4 story_camera_matrix(const glm::mat4* world, int view);
const float STORY_FOV_Y = 1.0f;

// The title, group and credits of the intro (story.txt's; the cards and the .nfo show them).
const char* story_title();
const char* story_group();
const char* story_thanks();
int story_credits(const char* const (**credits)[2]);

struct Walk;
const Walk& story_walk();
