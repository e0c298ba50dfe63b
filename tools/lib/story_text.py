"""The story's text (src/animation/story.txt): parser shared by tools/storyc, which compiles it
into the intro's keyframe stream, and tools/package, which reads the credits from it.

The format, a statement per line (`#` starts a comment):

    tempo 120 4/4                 the grid: beats per minute and beats per bar; the C++ build
                                  checks that it is src/content/tempo.h's
    length TIME                   the end of the timeline (the intro exits there)
    title TEXT                    the intro's name (the title card, the credits, the .nfo)
    group TEXT                    who made it
    credit ROLE TEXT              a line of the credits (ROLE one word), in order
    thanks TEXT                   the thanks line
    walk NAME VALUE ...           parameters of the walk (src/animation/walk.h, member names);
                                  VALUE: a number, `Nb` (N beats) or a TIME (beats from 0)
    TIME WHAT ...                 something that happens at TIME (below)
        JOINT COMPONENT VALUE ... (an indented line) what the key above sets

TIME is BAR or BAR:BEAT, counted from 0; BEAT may be a half (`11:2.5`): the stream's time unit
is an eighth note. WHAT, several per line in any order:

    key                           a keyframe of what the indented lines under it set: each joint
                                  component is interpolated over the keys that set it (C1, flat
                                  where two keys hold one value), whatever the other keys do
    cut                           a key whose values take effect at once: they jump at TIME
    view eyes|robot|start|stop    where the camera is: the robot's eyes (its view, the head not
                                  drawn); the rig riding on the robot's eyes; the rig fixed where
                                  the robot's eyes start, or where they stop
    flash                         a white flash that fades over a beat
    fade in|out BEATS             from black / to black over BEATS beats
    card title|credits|none       a text card fades in (or the shown one fades out) over a beat
    visor PERCENT                 the visor's glow goes to PERCENT (0-100) over a bar
    beat NAME                     a named instant (`intro-headless info`, the goldens, the tests)

JOINT is a joint of src/animation/rig.h in lower case without the J_ (head, camera_pivot);
COMPONENT is x y z (metres, relative to the parent) or pitch yaw roll (degrees, Euler angles
applied yaw, then pitch, then roll). Angles may leave [-180, 180): the decoder takes the turn
nearest to the previous key's, so consecutive keys of one angle must differ by less than 180.
"""

import re

COMPONENTS = ("x", "y", "z", "pitch", "yaw", "roll")  # the stream's mask bits 0..5
VIEWS = ("eyes", "robot", "start", "stop")
CARDS = ("none", "title", "credits")


class StoryError(Exception):
    """A mistake in the text, at (line, column), both from 1."""

    def __init__(self, line, column, message):
        super().__init__(message)
        self.line, self.column, self.message = line, column, message


class Entry:
    """What one indented line sets: joint, {component: value}, the line it came from."""

    def __init__(self, joint, values, line):
        self.joint, self.values, self.line = joint, values, line


class Key:
    def __init__(self, eighths, cut, line):
        self.eighths, self.cut, self.line = eighths, cut, line
        self.entries = []


class Event:
    def __init__(self, eighths, kind, arg, line):
        self.eighths, self.kind, self.arg, self.line = eighths, kind, arg, line


class Story:
    def __init__(self):
        self.bpm = None
        self.beats_per_bar = None
        self.length = None  # eighths
        self.title = None
        self.group = None
        self.credits = []  # (role, text)
        self.thanks = None
        self.walk = []  # (name, kind, value, line): kind "number" | "beats"
        self.keys = []
        self.events = []
        self.beats = []  # (name, eighths, line)


_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)$")
_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_TIME = re.compile(r"^(\d+)(:(\d+(\.5|\.0)?))?$")


def _tokens(text):
    """(column from 1, token) of the words of a line, a comment cut off."""
    out = []
    for m in re.finditer(r"\S+", text):
        if m.group().startswith("#"):
            break
        out.append((m.start() + 1, m.group()))
    return out


def _number(line, column, token):
    if not _NUMBER.match(token):
        raise StoryError(line, column, "'%s' is not a number" % token)
    return float(token)


def _time(story, line, column, token):
    """A TIME token in eighth notes from the start."""
    m = _TIME.match(token)
    if not m:
        raise StoryError(line, column, "'%s' is not a time (BAR or BAR:BEAT, e.g. 11:2.5)" % token)
    if story.beats_per_bar is None:
        raise StoryError(line, column, "a time before the `tempo` line")
    bar = int(m.group(1))
    beat = float(m.group(3)) if m.group(3) else 0.0
    if beat >= story.beats_per_bar:
        raise StoryError(line, column, "beat %g of a %d-beat bar (beats count from 0)"
                         % (beat, story.beats_per_bar))
    return int(round((bar * story.beats_per_bar + beat) * 2))


def _rest(text, column):
    return text[column - 1:].split("#", 1)[0].strip()


def parse(text):
    """The Story of `text`; raises StoryError on the first mistake."""
    story = Story()
    current = None  # the key indented lines add to
    last_eighths = 0
    for number, raw in enumerate(text.splitlines(), 1):
        words = _tokens(raw)
        if not words:
            continue
        column, first = words[0]
        if raw[:1] in (" ", "\t"):  # an entry of the key above
            if current is None:
                raise StoryError(number, column, "an indented line belongs under a `key` or `cut`")
            if not _NAME.match(first):
                raise StoryError(number, column, "'%s' is not a joint name" % first)
            values = {}
            rest = words[1:]
            if not rest:
                raise StoryError(number, column, "joint '%s' sets nothing" % first)
            if len(rest) % 2:
                c, t = rest[-1]
                raise StoryError(number, c, "'%s' has no value" % t)
            for i in range(0, len(rest), 2):
                (c, name), (vc, value) = rest[i], rest[i + 1]
                if name not in COMPONENTS:
                    raise StoryError(number, c, "unknown component '%s' (one of %s)"
                                     % (name, " ".join(COMPONENTS)))
                if name in values:
                    raise StoryError(number, c, "'%s' set twice" % name)
                values[name] = _number(number, vc, value)
            current.entries.append(Entry(first, values, number))
            continue
        if first == "tempo":
            if len(words) != 3 or not re.match(r"^\d+$", words[1][1]) \
                    or not re.match(r"^\d+/4$", words[2][1]):
                raise StoryError(number, column, "expected `tempo BPM N/4`")
            story.bpm = int(words[1][1])
            story.beats_per_bar = int(words[2][1].split("/")[0])
            if story.bpm <= 0 or story.beats_per_bar <= 0:
                raise StoryError(number, words[1][0], "the tempo must be positive")
            current = None
            continue
        if first == "length":
            if len(words) != 2:
                raise StoryError(number, column, "expected `length TIME`")
            story.length = _time(story, number, words[1][0], words[1][1])
            if story.length <= 0:
                raise StoryError(number, words[1][0], "the timeline needs a length")
            current = None
            continue
        if first in ("title", "group", "thanks"):
            if len(words) < 2:
                raise StoryError(number, column, "`%s` needs a text" % first)
            value = _rest(raw, words[1][0])
            if not all(32 <= ord(ch) < 127 for ch in value):
                raise StoryError(number, words[1][0], "only printable ASCII: the font has no more")
            setattr(story, first, value)
            current = None
            continue
        if first == "credit":
            if len(words) < 3:
                raise StoryError(number, column, "expected `credit ROLE TEXT`")
            story.credits.append((words[1][1], _rest(raw, words[2][0])))
            current = None
            continue
        if first == "walk":
            rest = words[1:]
            if not rest or len(rest) % 2:
                raise StoryError(number, column, "expected `walk NAME VALUE ...`")
            for i in range(0, len(rest), 2):
                (c, name), (vc, value) = rest[i], rest[i + 1]
                if not _NAME.match(name):
                    raise StoryError(number, c, "'%s' is not a parameter name" % name)
                if ":" in value:
                    story.walk.append((name, "beats", _time(story, number, vc, value) / 2, number))
                elif value.endswith("b"):
                    story.walk.append((name, "beats", _number(number, vc, value[:-1]), number))
                else:
                    story.walk.append((name, "number", _number(number, vc, value), number))
            current = None
            continue
        if not first[0].isdigit():
            raise StoryError(number, column, "unknown statement '%s'" % first)
        eighths = _time(story, number, column, first)
        if eighths < last_eighths:
            raise StoryError(number, column, "time goes back (%s is before the line above)" % first)
        last_eighths = eighths
        current = None
        i = 1
        if i >= len(words):
            raise StoryError(number, column, "nothing happens at %s" % first)
        while i < len(words):
            c, what = words[i]
            i += 1

            def argument(kind):
                nonlocal i
                if i >= len(words):
                    raise StoryError(number, c, "`%s` needs %s" % (what, kind))
                i += 1
                return words[i - 1]

            def one_of(name, options, kind):
                column, arg = argument(kind)
                if arg not in options:
                    raise StoryError(number, column, "unknown %s '%s' (one of %s)" % (name, arg, " ".join(options)))
                return arg

            if what in ("key", "cut"):
                if current is not None:
                    raise StoryError(number, c, "one key per line")
                current = Key(eighths, what == "cut", number)
                story.keys.append(current)
            elif what == "view":
                arg = one_of("view", VIEWS, "eyes, robot, start or stop")
                story.events.append(Event(eighths, "view", arg, number))
            elif what == "flash":
                story.events.append(Event(eighths, "flash", None, number))
            elif what == "fade":
                ac, direction = argument("in or out")
                if direction not in ("in", "out"):
                    raise StoryError(number, ac, "`fade` goes `in` or `out`, not '%s'" % direction)
                bc, beats = argument("a length in beats")
                length = _number(number, bc, beats)
                if length <= 0 or length * 2 != int(length * 2) or length * 2 > 255:
                    raise StoryError(number, bc, "a fade lasts 0.5 to 127.5 beats, in halves")
                story.events.append(Event(eighths, "fade_" + direction, int(length * 2), number))
            elif what == "card":
                arg = one_of("card", CARDS, "title, credits or none")
                story.events.append(Event(eighths, "card", arg, number))
            elif what == "visor":
                ac, arg = argument("a glow in percent")
                if not re.match(r"^\d+$", arg) or int(arg) > 100:
                    raise StoryError(number, ac, "the visor's glow is a percentage, 0 to 100, not '%s'" % arg)
                story.events.append(Event(eighths, "visor", int(arg), number))
            elif what == "beat":
                ac, arg = argument("a name")
                if not _NAME.match(arg):
                    raise StoryError(number, ac, "'%s' is not a beat name (a-z, 0-9, _)" % arg)
                if any(b[0] == arg for b in story.beats):
                    raise StoryError(number, ac, "beat '%s' named twice" % arg)
                story.beats.append((arg, eighths, number))
            else:
                raise StoryError(number, c, "unknown '%s' (key, cut, view, flash, fade, card, visor, beat)"
                                 % what)
    if story.bpm is None:
        raise StoryError(1, 1, "no `tempo` line")
    if story.length is None:
        raise StoryError(1, 1, "no `length` line")
    if story.title is None:
        raise StoryError(1, 1, "no `title` line")
    if not story.keys:
        raise StoryError(1, 1, "no keyframe")
    if story.keys[0].eighths != 0:
        raise StoryError(story.keys[0].line, 1, "the first key must be at 0")
    return story


def read(path):
    with open(path, encoding="utf-8") as f:
        return parse(f.read())
