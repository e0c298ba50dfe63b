// output.h - writing the packer's outputs (the exe, the report, the JSON sidecar) so that a
// failure never leaves a truncated file over a good one.
#pragma once

#include "pe.h"

#include <string>
#include <vector>

namespace pack {

struct Output {
    std::string path;
    Bytes data;
};

Bytes to_bytes(const std::string& s);

// Writes every output, or refuses ("cannot write PATH: reason") having replaced none of the
// regular files. A regular file (or a new one) is written to a temporary file in the same
// folder, synced, then renamed over it: it keeps its mode, a new file gets 0666 & ~umask. A
// symbolic link is followed (the link stays, its target is replaced; a dangling link's target
// is created). A FIFO or a device is written through (it cannot be replaced: it is not ours).
// A folder is refused. Written-through outputs go first, then the renames.
void write_outputs(const std::vector<Output>& outputs);

} // namespace pack
