// The story's timeline: the authored tracks (story.txt, compiled by tools/storyc into
// story_data.h) for the camera rig and the robot's gestures, the procedural walk, the lights,
// and the direction's events. At first use they are merged into the one animation: a keyframe
// on a grid fine enough for the walk (and two at every cut), each holding the whole pose.
#include "animation/story.h"
#include "animation/story_stream.h" // what story_data.h's values are written in
#include "animation/walk.h"
#include "content/lights.h"
#include "content/tempo.h"
#include <math.h>
#include <string.h>

namespace {

#include "story_data.h" // generated at build time from story.txt

static_assert(STORY_BPM == TEMPO_BPM && STORY_BEATS_PER_BAR == BEATS_PER_BAR,
              "story.txt's tempo line must be src/content/tempo.h's");

#if !INTRO_EDIT
const float DURATION = STORY_LENGTH_EIGHTHS * ANIM_TIME_UNIT;
const int EVENT_COUNT = sizeof story_events / 3;
const int BEAT_COUNT = sizeof story_beat_marks / sizeof story_beat_marks[0];
const int BEAT_CAPACITY = BEAT_COUNT;
#define STORY_KEY_BYTES int(sizeof story_keys)
#else
// build/intro-edit reloads the story (story_edit_load): the same names, read through the data
// in force, which starts as the build's.
StoryData edit_story = {story_keys,       int(sizeof story_keys), story_events,
                        int(sizeof story_events / 3), story_beat_marks,
                        int(sizeof story_beat_marks / sizeof story_beat_marks[0]),
                        STORY_LENGTH_EIGHTHS, story_walk_parameters};
const int BEAT_CAPACITY = 256;
#define story_keys            edit_story.keys
#define STORY_KEY_BYTES       edit_story.key_bytes
#define story_events          edit_story.events
#define story_beat_marks      edit_story.beats
#define story_walk_parameters edit_story.walk_parameters
#define EVENT_COUNT           edit_story.event_count
#define BEAT_COUNT            edit_story.beat_count
#define DURATION              (edit_story.length_eighths * ANIM_TIME_UNIT)
#endif
const int CUTS_MAX = 32;

Animation story; // zero until built (POD: no constructor runs)
Walk walk;
bool walk_ready;
float cuts[CUTS_MAX];
int cut_count;
glm::vec3 head_bind; // the head joint in bind pose (world)

// The view in force at `time` (`before`: just before it, where a view starts exactly there).
int view_at(float time, bool before)
{
    int view = STORY_VIEW_START;
    float t = 0;
    for (int e = 0; e < EVENT_COUNT; ++e) {
        const unsigned char* x = story_events + 3 * e;
        t += x[0] * ANIM_TIME_UNIT;
        if (before ? t >= time : t > time) break;
        if (x[1] == STORY_EVENT_VIEW) view = x[2];
    }
    return view;
}

void add_cut(float time)
{
    for (int i = 0; i < cut_count; ++i)
        if (fabsf(cuts[i] - time) < 1e-4f) return;
    if (cut_count == CUTS_MAX) return;
    int i = cut_count++;
    for (; i > 0 && cuts[i - 1] > time; --i) cuts[i] = cuts[i - 1]; // kept sorted
    cuts[i] = time;
}

void build()
{
    const Walk& w = story_walk();
    JointPose bind[JOINT_COUNT];
    rig_bind_joint_poses(bind);
    JointKey start[JOINT_COUNT];
    for (int j = 0; j < JOINT_COUNT; ++j) start[j] = {bind[j].position, glm::vec3(0)};
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    glm::mat4 bind_world[JOINT_COUNT];
    rig_world_matrices(rig, bind, bind_world);
    head_bind = glm::vec3(bind_world[J_HEAD][3]);

    AnimationTracks tracks;
    animation_decode(story_keys, STORY_KEY_BYTES, start, tracks);
    // The instants where the picture jumps: the stream's cuts and the changes of view.
    for (int i = 0; i < tracks.cut_count; ++i) add_cut(tracks.cut_times[i]);
    float t = 0;
    for (int e = 0; e < EVENT_COUNT; ++e) {
        t += story_events[3 * e] * ANIM_TIME_UNIT;
        if (story_events[3 * e + 1] == STORY_EVENT_VIEW && t > 0) add_cut(t);
    }

    // Keyframes on the walk's grid (every authored instant lies on it: an eighth note is a
    // whole number of grid steps in the story's walk), two at each cut: before and after.
    float step = walk_key_step(w);
    int grid = int(DURATION / step + 0.5f) + 1;
    story.duration = DURATION;
    story.keyframe_count = grid + cut_count;
    story.keyframes = new Keyframe[story.keyframe_count];
    int n = 0, c = 0;
    for (int g = 0; g < grid; ++g) {
        float time = g * step;
        if (g == grid - 1) time = DURATION;
        bool at_cut = c < cut_count && fabsf(cuts[c] - time) < 0.5f * step;
        if (at_cut) time = cuts[c++];
        for (int side = at_cut ? 0 : 1; side < 2; ++side) {
            Keyframe& key = story.keyframes[n++];
            bool before = side == 0;
            key.time = time;
            for (int j = 0; j < JOINT_COUNT; ++j)
                for (int k = 0; k < ANIM_CHANNELS; ++k)
                    (&key.pose[j].position.x)[k] = animation_track_value(
                        tracks.channel[j][k], time, (&start[j].position.x)[k], before);
            walk_pose(w, time, key.pose);
            // The camera pivot sits on its anchor: the robot's eyes, where they are now (along
            // the corridor only, so the camera does not shake with the gait), start or stop.
            int view = view_at(time, before);
            float z = view == STORY_VIEW_START  ? 0
                      : view == STORY_VIEW_STOP ? walk_distance(w)
                                                : walk_root_z(w, time);
            key.pose[J_CAMERA_PIVOT].position += rig_eye() + glm::vec3(0, 0, z);
        }
    }
    story.keyframe_count = n;
    animation_tracks_free(tracks);
}

float smooth(float x)
{
    x = x < 0 ? 0 : (x > 1 ? 1 : x);
    return x * x * (3 - 2 * x);
}

} // namespace

const Animation& story_animation()
{
    if (!story.keyframes) build();
    return story;
}

float story_duration() { return DURATION; }
int story_keyframe_count() { return story_animation().keyframe_count; }
int animation_data_bytes() { return STORY_KEY_BYTES + EVENT_COUNT * 3; }

const Walk& story_walk()
{
    if (!walk_ready) {
        story_walk_parameters(walk);
        walk_ready = true;
    }
    return walk;
}

int story_beats(const StoryBeat** out)
{
    static StoryBeat beats[BEAT_CAPACITY];
    for (int b = 0; b < BEAT_COUNT; ++b)
        beats[b] = {story_beat_marks[b].name, story_beat_marks[b].eighths * ANIM_TIME_UNIT};
    *out = beats;
    return BEAT_COUNT;
}

int story_cuts(const float** times)
{
    story_animation();
    *times = cuts;
    return cut_count;
}

const char* story_title() { return story_title_text; }
const char* story_group() { return story_group_text; }
const char* story_thanks() { return story_thanks_text; }
int story_credits(const char* const (**credits)[2])
{
    *credits = story_credit_lines;
    return STORY_CREDIT_COUNT;
}

#if INTRO_EDIT
void story_edit_load(const StoryData& data)
{
    edit_story = data;
    if (edit_story.beat_count > BEAT_CAPACITY) edit_story.beat_count = BEAT_CAPACITY;
    delete[] story.keyframes; // rebuilt at the next use, with the cuts and the walk
    story = Animation();
    cut_count = 0;
    walk = Walk();
    walk_ready = false;
}
#endif

void story_pose(float time, JointPose* pose)
{
    if (time < 0) time = 0;
    if (time > DURATION) time = DURATION;
    animation_sample(story_animation(), time, pose);
}

glm::mat4 story_camera_matrix(const glm::mat4* world, int view)
{
    if (view != STORY_VIEW_EYES) return world[J_CAMERA];
    story_animation(); // (head_bind)
    // Out of the eyes, looking where the face looks (+z of the head's frame: the camera's -z).
    glm::mat4 eyes = world[J_HEAD];
    eyes[3] = world[J_HEAD] * glm::vec4(rig_eye() - head_bind, 1);
    eyes[0] = -eyes[0];
    eyes[2] = -eyes[2];
    return eyes;
}

void story_direction(float time, StoryDirection& d)
{
    memset(&d, 0, sizeof d);
    const float beat = seconds_per_beat();
    d.view = STORY_VIEW_START;
    float t = 0, view_at = 0, flash_at = -1e9f, fade_at = 0, fade_length = 0, card_at = 0,
          card_off = -1;
    int fade = -1, card = STORY_CARD_NONE, shown = STORY_CARD_NONE;
    float visor_from = 0, visor_to = 0, visor_at = 0;
    for (int e = 0; e < EVENT_COUNT; ++e) {
        const unsigned char* x = story_events + 3 * e;
        t += x[0] * ANIM_TIME_UNIT;
        if (t > time) break;
        switch (x[1]) {
        case STORY_EVENT_VIEW: d.view = x[2], view_at = t; break;
        case STORY_EVENT_FLASH: flash_at = t; break;
        case STORY_EVENT_CARD:
            if (x[2] != STORY_CARD_NONE)
                shown = card = x[2], card_at = t;
            else
                card = STORY_CARD_NONE, card_off = t;
            break;
        case STORY_EVENT_VISOR:
            visor_from += (visor_to - visor_from) * smooth((t - visor_at) / (BEATS_PER_BAR * beat));
            visor_to = x[2] * 0.01f, visor_at = t;
            break;
        default: fade = x[1], fade_at = t, fade_length = x[2] * ANIM_TIME_UNIT; break;
        }
    }
    d.view_since = time - view_at;
    if (fade >= 0) {
        float f = smooth((time - fade_at) / fade_length);
        d.fade = fade == STORY_EVENT_FADE_IN ? 1 - f : f;
    }
    // The flash: 60 % white at the cut, gone half a beat later.
    float since_flash = (time - flash_at) / (0.5f * beat);
    d.flash = since_flash < 1 ? 0.6f * (1 - since_flash) * (1 - since_flash) : 0;
    d.hud = d.view == STORY_VIEW_EYES ? smooth(d.view_since / beat) : 0;
    d.card = shown;
    d.card_alpha = card != STORY_CARD_NONE ? smooth((time - card_at) / beat)
                                           : 1 - smooth((time - card_off) / beat);
    if (shown == STORY_CARD_NONE) d.card_alpha = 0;
    d.visor =
        visor_from + (visor_to - visor_from) * smooth((time - visor_at) / (BEATS_PER_BAR * beat));
}

void story_evaluate(float time, StoryFrame& frame)
{
    memset(&frame, 0, sizeof frame);
    if (time < 0) time = 0;
    if (time > DURATION) time = DURATION;
    story_direction(time, frame.direction);
    Joint rig[JOINT_COUNT];
    rig_bind_pose(rig);
    JointPose pose[JOINT_COUNT];
    story_pose(time, pose);
    glm::mat4 world[JOINT_COUNT];
    rig_world_matrices(rig, pose, world);
    rig_skinning_matrices(rig, world, frame.joints);
    frame.walked = pose[J_ROOT].position.z;

    // The camera: translation and rotation out of the camera's world matrix.
    int view = frame.direction.view;
    glm::mat4 camera = story_camera_matrix(world, view);
    frame.eye = glm::vec3(camera[3]);
    glm::mat3 rotation = glm::mat3(camera);
    glm::mat3 inverse_rotation = glm::transpose(rotation); // rigid: inverse = transpose
    frame.view = glm::mat4(inverse_rotation);
    frame.view[3] = glm::vec4(-(inverse_rotation * frame.eye), 1);
    frame.fov_y = STORY_FOV_Y;
    glm::vec3 forward = -rotation[2];
    frame.heading = atan2f(forward.x, forward.z) * (180 / 3.14159265f);
    // In its own eyes the robot's head is not drawn: its bodies collapse to a point.
    if (view == STORY_VIEW_EYES) {
        frame.joints[J_HEAD] = glm::mat4(0);
        frame.joints[J_HEAD][3] = world[J_HEAD][3];
    }

    const Light* lights = light_table();
    for (int i = 0; i < LIGHT_COUNT; ++i) frame.light_intensity[i] = light_level(lights[i], time);
}
