#include "platform/edit/sound.h"
#include "audio/dsp.h"
#include "audio/render.h"
#include "audio/song.h"
#include "audio/soundtrack.h"
#include <SDL.h>
#include <atomic>
#include <mutex>
#include <stdio.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

SDL_AudioDeviceID device;
std::mutex mutex; // guards pcm and frames against the callback
const short* pcm; // interleaved stereo
int frames;
std::vector<short> rerendered[2]; // the buffers of re-renders (alternating: one is playing)
int next_buffer;
std::atomic<long long> play_frame; // the callback's position
std::atomic<bool> audible;

std::string song_path;
long long song_modified;
std::thread worker;
std::atomic<bool> worker_done;
std::string worker_message;
bool worker_ok;
WaveTables* tables;

long long modified_ns(const std::string& path)
{
    struct stat s;
    if (stat(path.c_str(), &s) != 0) return -1;
    return (long long)s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec;
}

void callback(void*, Uint8* stream, int bytes)
{
    short* out = (short*)stream;
    int count = bytes / 4;
    long long at = play_frame.load();
    std::lock_guard<std::mutex> lock(mutex);
    bool on = audible.load();
    for (int i = 0; i < count; ++i) {
        long long f = at + i;
        bool inside = on && pcm && f >= 0 && f < frames;
        out[2 * i] = inside ? pcm[2 * f] : 0;
        out[2 * i + 1] = inside ? pcm[2 * f + 1] : 0;
    }
    if (on) play_frame.store(at + count);
}

double seconds_since(Uint64 t0)
{
    return double(SDL_GetPerformanceCounter() - t0) / SDL_GetPerformanceFrequency();
}

// On the worker thread: compile the text with tools/songc, decode, render the whole song.
void rerender(std::vector<short>* out)
{
    Uint64 t0 = SDL_GetPerformanceCounter();
    char bin[] = "/tmp/intro-edit-song-XXXXXX";
    int fd = mkstemp(bin);
    if (fd >= 0) close(fd);
    std::string command = std::string(INTRO_PYTHON) + " '" + INTRO_SOURCE_DIR "/tools/songc' '" +
                          song_path + "' --bin '" + bin + "' 2>&1";
    FILE* p = popen(command.c_str(), "r");
    std::string said;
    char line[1024];
    while (p && fgets(line, sizeof line, p)) said += line;
    int status = p ? pclose(p) : -1;
    worker_ok = false;
    if (status != 0) {
        unlink(bin);
        while (!said.empty() && said.back() == '\n') said.pop_back();
        worker_message = said.empty() ? "songc failed" : said;
        return;
    }
    double compiled = seconds_since(t0);
    std::vector<unsigned char> bytes;
    if (FILE* f = fopen(bin, "rb")) {
        int c;
        while ((c = fgetc(f)) != EOF) bytes.push_back((unsigned char)c);
        fclose(f);
    }
    unlink(bin);
    Song song = {};
    if (!song_decode(bytes.data(), int(bytes.size()), song)) {
        worker_message = "the compiled song does not decode";
        return;
    }
    out->assign(2 * size_t(song.frames) + 2, 0);
    RenderJob job;
    int threads = int(std::thread::hardware_concurrency());
    render_begin(job, song, *tables, 0, song.frames, threads < 1 ? 1 : threads, out->data());
    render_run(job);
    render_end(job);
    int song_frames = song.frames;
    song_free(song);
    out->resize(2 * size_t(song_frames));
    char text[160];
    snprintf(text, sizeof text, "song re-rendered in %.2f s (songc %.2f s, synth %.2f s)",
             seconds_since(t0), compiled, seconds_since(t0) - compiled);
    worker_message = text;
    worker_ok = true;
}

} // namespace

bool sound_open(const std::string& song_text)
{
    song_path = song_text;
    song_modified = modified_ns(song_path);
    pcm = soundtrack_pcm();
    frames = soundtrack_frames();
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
        // No sound card (the tests' machines): the dummy driver still runs the callback.
        SDL_setenv("SDL_AUDIODRIVER", "dummy", 1);
        if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) return false;
    }
    SDL_AudioSpec want = {}, got = {};
    want.freq = SAMPLE_RATE;
    want.format = AUDIO_S16SYS;
    want.channels = 2;
    want.samples = 1024;
    want.callback = callback;
    device = SDL_OpenAudioDevice(0, 0, &want, &got, 0);
    if (!device) {
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        SDL_setenv("SDL_AUDIODRIVER", "dummy", 1);
        if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) return false;
        device = SDL_OpenAudioDevice(0, 0, &want, &got, 0);
        if (!device) return false;
    }
    fprintf(stderr, "intro-edit: sound through %s\n", SDL_GetCurrentAudioDriver());
    SDL_PauseAudioDevice(device, 0);
    return true;
}

void sound_close()
{
    if (worker.joinable()) worker.join();
    if (device) SDL_CloseAudioDevice(device);
    device = 0;
    delete tables;
    tables = 0;
}

void sound_follow(double seconds, bool on)
{
    long long want = (long long)(seconds * SAMPLE_RATE);
    long long at = play_frame.load();
    // A callback runs ahead of the picture by up to a buffer; a jump beyond 60 ms is a seek.
    if (!on || at - want > SAMPLE_RATE * 6 / 100 || want - at > SAMPLE_RATE * 6 / 100)
        play_frame.store(want);
    audible.store(on);
}

bool sound_rendering() { return worker.joinable() && !worker_done.load(); }

std::string sound_poll()
{
    if (worker.joinable() && worker_done.load()) {
        worker.join();
        if (worker_ok) {
            std::lock_guard<std::mutex> lock(mutex);
            pcm = rerendered[next_buffer].data();
            frames = int(rerendered[next_buffer].size() / 2);
            next_buffer ^= 1;
        }
        fprintf(stderr, "intro-edit: %s%s\n",
                worker_ok ? "" : "song not reloaded: ", worker_message.c_str());
        return worker_ok ? worker_message : "song: " + worker_message;
    }
    long long m = modified_ns(song_path);
    if (m == song_modified || m < 0 || worker.joinable()) return "";
    song_modified = m;
    fprintf(stderr, "intro-edit: %s changed: re-rendering the song\n", song_path.c_str());
    if (!tables) {
        tables = new WaveTables;
        wave_tables_build(*tables);
    }
    worker_done.store(false);
    std::vector<short>* out = &rerendered[next_buffer];
    worker = std::thread([out] {
        rerender(out);
        worker_done.store(true);
    });
    return "re-rendering the song";
}
