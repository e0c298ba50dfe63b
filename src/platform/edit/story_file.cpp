// The story reloads by the build's own rules: tools/storyc writes the header it writes at build
// time, and the C++ compiler the build used turns that header into a small shared object with
// the same macros (animation/story_stream.h), which is loaded and put in force. So there is no
// second reader of the story to drift from the first; a value the stream cannot hold is the
// same compile error at story.txt's line (storyc's #line) that the build would give.
#include "platform/edit/story_file.h"
#include "animation/story_stream.h"
#include <SDL.h>
#include <atomic>
#include <dlfcn.h>
#include <stdio.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace {

std::string path;
long long modified;
std::thread worker;
std::atomic<bool> done;
std::string result;  // the worker's line
std::string library; // the shared object it built ("" on failure)
int generation;

long long modified_ns(const std::string& p)
{
    struct stat s;
    if (stat(p.c_str(), &s) != 0) return -1;
    return (long long)s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec;
}

// Runs `command`; its output (stdout and stderr) in `said`; true on exit status 0.
bool run(const std::string& command, std::string& said)
{
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return false;
    char line[1024];
    said.clear();
    while (fgets(line, sizeof line, p)) said += line;
    return pclose(p) == 0;
}

// The line of a compiler's output that says what is wrong.
std::string first_error(const std::string& said)
{
    size_t at = said.find("error");
    if (at == std::string::npos) return said.substr(0, said.find('\n'));
    size_t start = said.rfind('\n', at);
    start = start == std::string::npos ? 0 : start + 1;
    return said.substr(start, said.find('\n', at) - start);
}

void compile(int n)
{
    Uint64 t0 = SDL_GetPerformanceCounter();
    std::string base =
        "/tmp/intro-edit-story-" + std::to_string(getpid()) + "-" + std::to_string(n);
    std::string header = base + ".h", source = base + ".cpp", object = base + ".so", said;
    library.clear();
    if (!run(std::string(INTRO_PYTHON) + " '" INTRO_SOURCE_DIR "/tools/storyc' '" + path +
                 "' -o '" + header + "'",
             said)) {
        result = said.substr(0, said.find('\n'));
        return;
    }
    double compiled = double(SDL_GetPerformanceCounter() - t0) / SDL_GetPerformanceFrequency();
    if (FILE* f = fopen(source.c_str(), "w")) {
        fprintf(f,
                "#include \"animation/story.h\"\n#include \"animation/story_stream.h\"\n"
                "#include \"animation/walk.h\"\n#include \"content/tempo.h\"\n#include \"%s\"\n"
                "static_assert(STORY_BPM == TEMPO_BPM && STORY_BEATS_PER_BAR == BEATS_PER_BAR,\n"
                "              \"story.txt's tempo line must be src/content/tempo.h's\");\n"
                "extern \"C\" StoryData intro_edit_story() {\n"
                "    return {story_keys, int(sizeof story_keys), story_events,\n"
                "            int(sizeof story_events / 3), story_beat_marks,\n"
                "            int(sizeof story_beat_marks / sizeof story_beat_marks[0]),\n"
                "            STORY_LENGTH_EIGHTHS, story_walk_parameters};\n}\n",
                header.c_str());
        fclose(f);
    }
    bool ok = run(std::string(INTRO_CXX) +
                      " -std=c++17 -shared -fPIC -O0 -w " INTRO_EDIT_FLAGS " -I'" INTRO_SOURCE_DIR
                      "/src' -I'" INTRO_SOURCE_DIR "/shaders' '" +
                      source + "' -o '" + object + "'",
                  said);
    unlink(header.c_str());
    unlink(source.c_str());
    if (!ok) {
        result = first_error(said);
        return;
    }
    library = object;
    char text[160];
    double all = double(SDL_GetPerformanceCounter() - t0) / SDL_GetPerformanceFrequency();
    snprintf(text, sizeof text, "story reloaded in %.2f s (storyc %.2f s, c++ %.2f s)", all,
             compiled, all - compiled);
    result = text;
}

} // namespace

void story_file_watch(const std::string& p)
{
    path = p;
    modified = modified_ns(path);
}

std::string story_file_poll()
{
    if (worker.joinable() && done.load()) {
        worker.join();
        std::string line = result;
        if (!library.empty()) {
            // Kept loaded: the story's data lives in it (a few kB per reload).
            void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
            unlink(library.c_str());
            typedef StoryData (*Get)();
            Get get = handle ? (Get)dlsym(handle, "intro_edit_story") : nullptr;
            if (get) {
                story_edit_load(get());
            } else {
                line = std::string("cannot load the compiled story: ") + dlerror();
                library.clear();
            }
        }
        fprintf(stderr, "intro-edit: %s%s\n", library.empty() ? "story not reloaded: " : "",
                line.c_str());
        return library.empty() ? "story: " + line : line;
    }
    long long m = modified_ns(path);
    if (m == modified || m < 0 || worker.joinable()) return "";
    modified = m;
    fprintf(stderr, "intro-edit: %s changed: recompiling the story\n", path.c_str());
    done.store(false);
    int n = ++generation;
    worker = std::thread([n] {
        compile(n);
        done.store(true);
    });
    return "recompiling the story";
}

void story_file_close()
{
    if (worker.joinable()) worker.join();
}
