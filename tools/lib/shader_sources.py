"""The project's shader files as the build sees them: stage files, and our `#include "x.glsl"`
convention resolved (each file once per shader, nested, relative to the including file).
Host-side helper for the size ledger and the shader tests; the build itself embeds through
tools/glslmin, whose preprocess stage follows the same rule."""
import os
import re

STAGES = (".vert", ".frag", ".comp", ".geom", ".tesc", ".tese")
_INCLUDE = re.compile(r'\s*#\s*include\s+"([^"]+)"')


def stage_files(folder):
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(STAGES))


def resolve_includes(path, seen=None, keep_lines=False):
    """The shader's text with includes pasted in. keep_lines leaves an empty line where each
    include stood, so that compiler messages point near the including file's lines."""
    seen = set() if seen is None else seen
    out = []
    with open(path) as f:
        for line in f:
            m = _INCLUDE.match(line)
            if not m:
                out.append(line)
                continue
            target = os.path.join(os.path.dirname(path), m.group(1))
            if target not in seen:
                seen.add(target)
                out.append(resolve_includes(target, seen, keep_lines))
            if keep_lines:
                out.append("\n")
    return "".join(out)
