// Every file the runner writes goes through here, so that a failed or interrupted write never
// costs the file that was there before, and the path keeps being what it was:
//   - nothing at PATH, or a regular file: the bytes go to a temporary file in the same folder
//     ("NAME.XXXXXX.part"), which is renamed over PATH only when complete and flushed to disk;
//     the result has the permissions the umask gives a new file (0666 & ~umask);
//   - a symlink: followed; the link stays, what it points to is replaced as above (a link to
//     nothing is refused);
//   - a FIFO or a character device (a pipe, /dev/stdout, /dev/null): written through, as a
//     shell's `>` would; there is nothing to replace and nothing to make atomic;
//   - anything else (a folder, a socket, a block device): refused with a message.
// An interruption (SIGINT, SIGTERM, SIGHUP) while a temporary file is open removes it (unless
// the command handles those signals itself, as video does).
#pragma once
#include <stdio.h>
#include <string>

struct OutputFile {
    std::string path; // where the bytes end up (a symlink followed)
    std::string temp; // the temporary file; empty when writing through a FIFO or device
    FILE* file = nullptr;
};

// What writing `path` would do, checked before any work: "" when it can be written, else why
// not (one line naming the path). `regular_only` refuses FIFOs and devices too (a video's MP4
// needs a seekable file). On success `resolved` is the path with a symlink followed.
std::string output_problem(const std::string& path, bool regular_only, std::string* resolved);

// Opens the place to write `path`. Returns false with `error` set.
bool output_begin(const std::string& path, OutputFile& out, std::string& error);
// Flushes, closes and publishes the file under its name. On failure nothing changed at the path.
bool output_commit(OutputFile& out, std::string& error);
// Drops a file that will not be finished (removes the temporary file).
void output_abandon(OutputFile& out);

// A folder the run made for its outputs: an interruption removes it too, if it is still empty.
void output_created_folder(const std::string& dir);

// The permissions a new file gets under the process's umask (0666 & ~umask).
unsigned output_mode();
