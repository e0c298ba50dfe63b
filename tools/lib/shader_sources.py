"""The project's shader files as the build sees them, for the host-side scripts (the shader
compile test): stage files, and `#include "x.glsl"` resolved by glslmin's own resolver
(tools/glslmin_lib/preprocess.py, resolve_includes), the one the build embeds through, so the
scripts and the exe can never disagree about what a shader contains."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from glslmin_lib import GlslError  # noqa: E402,F401  (re-exported for the scripts)
from glslmin_lib.preprocess import resolve_includes as _resolve  # noqa: E402

STAGES = (".vert", ".frag", ".comp", ".geom", ".tesc", ".tese")


def stage_files(folder):
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(STAGES))


def resolve_includes(path):
    """(text, origins): the shader's text with includes pasted in, and for each line of it the
    (file, line) it comes from, so that a compiler message can point at the line the user edits.
    Raises GlslError (FILE:LINE:COL: message) for an unreadable or malformed include."""
    return _resolve(path)


def source_line(origins, line):
    """'file:line' of line `line` (1-based) of a resolved text, or None past its end."""
    if 1 <= line <= len(origins):
        f, n = origins[line - 1]
        return f"{f}:{n}"
    return None
