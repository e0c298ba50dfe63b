// audio: the soundtrack as a WAV file, rendered by the same synth the exe runs (no GL needed).
#include "platform/headless/runner.h"
#include "platform/headless/output_file.h"
#include "audio/render.h"
#include "audio/soundtrack.h"
#include "audio/workers.h"
#include <chrono>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

namespace {

void put16(unsigned char* p, unsigned v) { p[0] = v & 255, p[1] = (v >> 8) & 255; }
void put32(unsigned char* p, unsigned v) { put16(p, v & 0xffff), put16(p + 2, v >> 16); }

} // namespace

namespace {

// The 44-byte RIFF header and the samples (little-endian 16-bit already: x86) into `f`.
bool put_wav(FILE* f, const short* pcm, int frames)
{
    unsigned bytes = unsigned(frames) * 4;
    unsigned char head[44] = {'R', 'I', 'F', 'F', 0,  0, 0, 0, 'W', 'A', 'V', 'E',
                              'f', 'm', 't', ' ', 16, 0, 0, 0, 1,   0,   2,   0};
    put32(head + 4, 36 + bytes);
    put32(head + 24, SAMPLE_RATE);
    put32(head + 28, SAMPLE_RATE * 4);
    put16(head + 32, 4);
    put16(head + 34, 16);
    memcpy(head + 36, "data", 4);
    put32(head + 40, bytes);
    return fwrite(head, 1, 44, f) == 44 && fwrite(pcm, 4, size_t(frames), f) == size_t(frames);
}

} // namespace

// For a file the caller made and will remove (video's temporary WAV for ffmpeg).
bool write_wav(const std::string& path, const short* pcm, int frames, std::string& error)
{
    FILE* f = fopen(path.c_str(), "wb");
    if (!f) {
        error = "cannot write " + path + ": " + strerror(errno);
        return false;
    }
    bool ok = put_wav(f, pcm, frames);
    ok = fclose(f) == 0 && ok;
    if (!ok) error = "cannot write " + path + ": " + strerror(errno);
    return ok;
}

int song_frame(double seconds) { return int(lround(seconds * SAMPLE_RATE)); }

namespace {

// A song other than the intro's: a stream from `tools/songc --bin` (an edited or soloed song).
bool render_song_file(const std::string& path, std::vector<short>& pcm, int& frames,
                      std::string& error)
{
    FILE* f = fopen(path.c_str(), "rb");
    if (!f) {
        error = "cannot read " + path + ": " + strerror(errno);
        return false;
    }
    std::vector<unsigned char> bytes;
    unsigned char chunk[4096];
    for (size_t n; (n = fread(chunk, 1, sizeof chunk, f)) > 0;)
        bytes.insert(bytes.end(), chunk, chunk + n);
    fclose(f);
    Song song;
    if (!song_decode(bytes.data(), int(bytes.size()), song)) {
        error = path + " is not a song stream (tools/songc --bin writes one)";
        return false;
    }
    frames = song.frames;
    pcm.assign(size_t(2) * frames, 0);
    WaveTables* tables = new WaveTables;
    wave_tables_build(*tables);
    RenderJob job;
    render_begin(job, song, *tables, 0, frames, worker_cpu_count(), pcm.data());
    render_run(job);
    render_end(job);
    delete tables;
    song_free(song);
    return true;
}

} // namespace

int command_audio(int argc, char** argv)
{
    // --song FILE is this command's own option; the rest are the runner's.
    std::string song_file;
    std::vector<char*> args(argv, argv + argc);
    for (size_t i = 2; i < args.size(); ++i)
        if (!strcmp(args[i], "--song")) {
            if (i + 1 >= args.size()) return usage_error("--song needs a value");
            song_file = args[i + 1];
            args.erase(args.begin() + i, args.begin() + i + 2);
            break;
        }
    argc = int(args.size());
    argv = args.data();
    Options options;
    if (!parse_options(argc, argv, 2, "--from --to --out", options)) return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (options.out.empty()) return usage_error("audio needs --out FILE.wav");
    double from = options.from >= 0 ? options.from : 0.0;
    double to = options.to >= 0 ? options.to : double(intro::duration());
    if (from >= to) {
        char text[128];
        snprintf(text, sizeof text, "--from %.3f is not before --to %.3f", from, to);
        return usage_error(text);
    }
    // Where the WAV goes is checked before the song renders (as the other commands do): a
    // folder, a missing folder or a dangling symlink is a bad command line.
    std::string problem = output_problem(options.out, false, nullptr);
    if (!problem.empty()) return usage_error(problem);

    auto start = std::chrono::steady_clock::now();
    std::vector<short> other;
    const short* pcm;
    int frames;
    if (song_file.empty()) {
        soundtrack_start(0);
        soundtrack_wait(-1);
        pcm = soundtrack_pcm();
        frames = soundtrack_frames();
    } else {
        std::string error;
        if (!render_song_file(song_file, other, frames, error)) {
            fprintf(stderr, "intro-headless: %s\n", error.c_str());
            return EXIT_FAILED;
        }
        pcm = other.data();
    }
    double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    int first = song_frame(from), last = song_frame(to);
    if (last > frames) last = frames;
    if (first > last) first = last;
    fprintf(stderr,
            "audio: the song (%.3f s) rendered in %.3f s on %d threads; writing %.3f..%.3f s\n",
            double(frames) / SAMPLE_RATE, took, worker_cpu_count(), from, to);

    // Through output_file.h: a half-written WAV never has the name, a symlink stays a link, a
    // FIFO or a device is written through, the umask gives the permissions.
    OutputFile out;
    std::string error;
    bool ok = output_begin(options.out, out, error);
    if (ok && !put_wav(out.file, pcm + 2 * first, last - first)) {
        error = "cannot write " + options.out + ": " + strerror(errno);
        output_abandon(out);
        ok = false;
    }
    if (ok && !output_commit(out, error)) error = "cannot write " + error, ok = false;
    if (!ok) {
        fprintf(stderr, "intro-headless: %s\n", error.c_str());
        return EXIT_FAILED;
    }
    printf("%s\n", options.out.c_str());
    return EXIT_OK;
}
