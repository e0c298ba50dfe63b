// The intro: the generated content played by the story's timeline (src/animation/story.cpp),
// and the direction's overlay laid out for the frame: the title card, the credits card, the
// robot's view readouts.
#include "config.h"
#include "content/font.h"
#include "content/tempo.h"
#include "scenes/scene.h"

namespace {

// A line of text (no C runtime here: the characters are copied and numbers formatted by hand).
struct Line {
    OverlayText& t;
    Line& text(const char* s)
    {
        while (*s && t.length < OVERLAY_TEXT_CHARS) t.chars[t.length++] = *s++;
        return *this;
    }
    // `value` with `digits` digits (leading zeros), a sign if asked, `decimals` of them after
    // a point.
    Line& number(float value, int digits, int decimals = 0, bool sign = false)
    {
        if (sign) text(value < 0 ? "-" : "+");
        if (value < 0) value = -value;
        int scale = 1;
        for (int d = 0; d < decimals; ++d) scale *= 10;
        int v = int(value * scale + 0.5f);
        char digit[12];
        int n = digits + decimals;
        for (int d = n - 1; d >= 0; --d, v /= 10) digit[d] = char('0' + v % 10);
        for (int d = 0; d < n; ++d) {
            if (d == digits) text(".");
            char c[2] = {digit[d], 0};
            text(c);
        }
        return *this;
    }
    Line& pad(int column)
    {
        while (t.length < column) text(" ");
        return *this;
    }
};

Line add_line(FrameInputs& frame, int style, float x, float y, float height, float alpha)
{
    OverlayText& t = frame.text[frame.text_count++];
    t.x = x, t.y = y, t.height = height, t.alpha = alpha, t.style = style, t.length = 0;
    return Line{t};
}

// Width of `characters` glyphs at cap height `height`, in the box's x units.
float text_width(int characters, float height)
{
    return (characters * FONT_ADVANCE - (FONT_ADVANCE - FONT_WIDTH)) * height / FONT_HEIGHT *
           ASPECT_H / ASPECT_W;
}

void centre(OverlayText& t) { t.x = 0.5f - 0.5f * text_width(t.length, t.height); }

void title_card(FrameInputs& frame, float alpha)
{
    Line group = add_line(frame, OVERLAY_STYLE_CARD, 0, 0.62f, 0.034f, alpha);
    centre(group.text(story_group()).t);
    Line title = add_line(frame, OVERLAY_STYLE_TITLE, 0, 0.40f, 0.15f, alpha);
    centre(title.text(story_title()).t);
}

// The credits in a block at the left; the last shot keeps the robot to the right of it.
void credits_card(FrameInputs& frame, float alpha)
{
    const float x = 0.08f;
    add_line(frame, OVERLAY_STYLE_TITLE, x, 0.66f, 0.08f, alpha).text(story_title());
    const char* const(*credits)[2];
    int count = story_credits(&credits);
    const float height = 0.032f, spacing = 0.066f;
    const int column = 10; // where the names start
    for (int i = 0; i <= count; ++i) {
        Line l = add_line(frame, OVERLAY_STYLE_CARD, x, 0.52f - spacing * i - (i == count) * 0.03f,
                          height, alpha);
        if (i < count)
            l.text(credits[i][0]).pad(column).text(credits[i][1]);
        else
            l.text("thanks").pad(column).text(story_thanks());
    }
}

// The robot's view: what its optics read out, typed in as the view boots.
void readouts(FrameInputs& frame, const StoryFrame& story, float time)
{
    const StoryDirection& d = story.direction;
    float a = d.hud;
    const float h = 0.036f, left = 0.07f, right = 0.93f, top = 0.88f, bottom = 0.085f;
    int lamps = 0;
    for (int i = 0; i < LIGHT_COUNT; ++i)
        lamps += light_table()[i].group == LIGHT_GROUP_CORRIDOR && story.light_intensity[i] > 0;
    int beats = int(time / seconds_per_beat());
    int first = frame.text_count;
    add_line(frame, OVERLAY_STYLE_HUD, left, top, h, a).text(story_title()).text(" optics");
    add_line(frame, OVERLAY_STYLE_HUD, left, top - 0.055f, h, a * 0.75f)
        .text("bar ")
        .number(float(beats / BEATS_PER_BAR), 2)
        .text(":")
        .number(float(beats % BEATS_PER_BAR), 1);
    Line heading = add_line(frame, OVERLAY_STYLE_HUD, 0, top, h, a);
    heading.text("hdg ").number(story.heading, 3, 0, true);
    heading.t.x = right - text_width(heading.t.length, h);
    add_line(frame, OVERLAY_STYLE_HUD, left, bottom, h, a)
        .text("dist ")
        .number(story.walked, 2, 1)
        .text(" m");
    Line lit = add_line(frame, OVERLAY_STYLE_HUD, 0, bottom, h, a);
    lit.text("lamps ").number(float(lamps), 2).text("/").number(float(CORRIDOR_LIGHT_COUNT), 2);
    lit.t.x = right - text_width(lit.t.length, h);
    // Typed in over the boot: each line shows the share of its characters the view has.
    for (int i = first; i < frame.text_count; ++i) {
        OverlayText& t = frame.text[i];
        t.length = int(t.length * (a * 1.5f > 1 ? 1 : a * 1.5f) + 0.5f);
    }
}

bool build(World& world)
{
    scene_add_content(world);
    return true;
}

void evaluate(float time, FrameInputs& frame)
{
    StoryFrame story;
    story_evaluate(time, story);
    scene_from_story(story, frame);
    const StoryDirection& d = story.direction;
    frame.fade = d.fade;
    frame.flash = d.flash;
    frame.hud = d.hud;
    // The visor glows as the story says (its visor track), not by scene_from_story's default.
    frame.visor_glow = d.visor;
    // The scan line sweeps down the view once a bar.
    float bar = seconds_per_beat() * BEATS_PER_BAR;
    frame.hud_scan = 1 - (time - bar * int(time / bar)) / bar;
    frame.text_count = 0;
    if (d.card == STORY_CARD_TITLE && d.card_alpha > 0) title_card(frame, d.card_alpha);
    if (d.card == STORY_CARD_CREDITS && d.card_alpha > 0) credits_card(frame, d.card_alpha);
    if (d.hud > 0) readouts(frame, story, time);
}

} // namespace

extern const Scene intro_scene = {"intro", build, evaluate};
