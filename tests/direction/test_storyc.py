#!/usr/bin/python3
"""tools/storyc: the real story compiles; every mistake in a story text is one line
`storyc: FILE:LINE:COL: message` and exit status 1, never a traceback."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STORYC = os.path.join(ROOT, "tools", "storyc")
STORY = os.path.join(ROOT, "src", "animation", "story.txt")
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

import story_text  # noqa: E402

HEAD = "tempo 120 4/4\nlength 4\ntitle T\n"
KEY = "0 key\n    camera_pivot yaw 0\n"


def run(text=None, args=None):
    with tempfile.TemporaryDirectory() as tmp:
        source = os.path.join(tmp, "story.txt")
        if text is not None:
            with open(source, "w") as f:
                f.write(text)
        out = os.path.join(tmp, "story_data.h")
        result = subprocess.run([sys.executable, STORYC] + (args if args is not None else [source, "-o", out]),
                                capture_output=True, text=True)
        header = None
        if os.path.exists(out):
            with open(out) as f:
                header = f.read()
        return result, header


class RealStory(unittest.TestCase):
    def test_compiles(self):
        result, header = run(args=[STORY, "-o", os.devnull])
        self.assertEqual(result.returncode, 0, result.stderr)
        story = story_text.read(STORY)
        self.assertEqual(story.bpm, 120)
        self.assertEqual(story.length, 40 * 4 * 2)  # 40 bars, in eighths
        self.assertTrue(story.title and story.group and story.credits)
        names = [b[0] for b in story.beats]
        self.assertEqual(len(names), len(set(names)))

    def test_header_maps_lines_back_to_the_text(self):
        result, header = run(HEAD + KEY + "1 beat here\n")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn('#line 5 "', header)  # the key's entry line
        self.assertIn("J_CAMERA_PIVOT, RY, A(0),", header)
        self.assertIn('{"here", 8},', header)
        self.assertIn("#define STORY_LENGTH_EIGHTHS 32", header)


class Mistakes(unittest.TestCase):
    def check(self, text, line, column, words):
        result, header = run(text)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        message = result.stderr.strip()
        self.assertEqual(len(message.splitlines()), 1, message)
        self.assertNotIn("Traceback", message)
        self.assertRegex(message, r"^storyc: .*story\.txt:%d:%d: " % (line, column))
        self.assertIn(words, message)
        self.assertIsNone(header)

    def test_unknown_statement(self):
        self.check(HEAD + "frobnicate 3\n" + KEY, 4, 1, "unknown statement")

    def test_bad_time(self):
        self.check(HEAD + KEY + "1:x beat a\n", 6, 1, "not a time")

    def test_beat_outside_the_bar(self):
        self.check(HEAD + KEY + "1:4 beat a\n", 6, 1, "beat 4 of a 4-beat bar")

    def test_time_goes_back(self):
        self.check(HEAD + KEY + "2 beat a\n1 beat b\n", 7, 1, "time goes back")

    def test_turn_of_half_a_circle_between_keys(self):
        self.check(HEAD + KEY + "1 key\n    camera_pivot yaw 190\n", 7, 1, "less than 180")

    def test_key_without_entries(self):
        self.check(HEAD + KEY + "1 key\n", 6, 1, "sets nothing")

    def test_indented_line_without_a_key(self):
        self.check(HEAD + "    head yaw 3\n" + KEY, 4, 5, "belongs under")

    def test_unknown_component(self):
        self.check(HEAD + "0 key\n    head spin 3\n", 5, 10, "unknown component 'spin'")

    def test_value_not_a_number(self):
        self.check(HEAD + "0 key\n    head yaw ten\n", 5, 14, "not a number")

    def test_beat_named_twice(self):
        self.check(HEAD + KEY + "1 beat a\n2 beat a\n", 7, 8, "named twice")

    def test_no_tempo(self):
        self.check("title T\n" + KEY, 2, 1, "before the `tempo` line")

    def test_after_the_end(self):
        self.check(HEAD + KEY + "5 beat late\n", 6, 1, "after the end")

    def test_title_beyond_the_font(self):
        self.check("tempo 120 4/4\nlength 4\ntitle Tr\u00e9ad\n" + KEY, 3, 7, "printable ASCII")

    def test_same_component_twice_at_one_instant(self):
        self.check(HEAD + KEY + "0 key\n    camera_pivot yaw 3\n", 7, 1, "a jump is a `cut`")

    def test_visor_percentage(self):
        self.check(HEAD + KEY + "1 visor 150\n", 6, 9, "a percentage")

    def test_fade_length(self):
        self.check(HEAD + KEY + "1 fade in 0\n", 6, 11, "a fade lasts")


class CommandLine(unittest.TestCase):
    def test_usage(self):
        result, _ = run(args=["only-one"])
        self.assertEqual(result.returncode, 2)
        self.assertIn("usage: storyc", result.stderr)

    def test_missing_file(self):
        result, _ = run(args=["/nonexistent/story.txt", "-o", os.devnull])
        self.assertEqual(result.returncode, 1)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("/nonexistent/story.txt", result.stderr)


if __name__ == "__main__":
    unittest.main()
