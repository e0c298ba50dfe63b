"""glslmin: the project's GLSL minifier (see tools/glslmin.md)."""


class GlslError(Exception):
    """An error located in a source file: printed as FILE:LINE:COL: message."""

    def __init__(self, file, line, col, message):
        super().__init__(message)
        self.file = file
        self.line = line
        self.col = col
        self.message = message

    def __str__(self):
        return '%s:%d:%d: %s' % (self.file, self.line, self.col, self.message)


def error_at(tok, message):
    """Build a GlslError located at a token (or anything with file/line/col)."""
    if tok is None:
        return GlslError('<input>', 1, 1, message)
    return GlslError(tok.file, tok.line, tok.col, message)
