// video: renders the timeline at fixed time steps and streams the frames to ffmpeg (H.264 MP4),
// with the soundtrack of the same span (AAC, 192 kbps) from a temporary WAV beside the output.
//
// Frame i shows the instant from + i / fps; there are round((to - from) * fps) frames. ffmpeg
// reads raw rgb24 frames on a pipe and writes a temporary file beside the final one
// (NAME.XXXXXX.part); only a capture that ffmpeg finished cleanly is renamed to NAME. An
// interruption (SIGINT, SIGTERM, SIGHUP), a failed write or a failed ffmpeg removes the
// temporary file. ffmpeg runs in its own process group so that Ctrl-C reaches only the runner,
// which then stops ffmpeg itself and cleans up.
#include "platform/headless/runner.h"
#include "audio/dsp.h"
#include "audio/soundtrack.h"
#include "platform/headless/output_file.h"
#include "gl/gl_util.h"
#include <algorithm>
#include <chrono>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <string>
#include <vector>

extern char** environ;

namespace {

const int EXIT_NO_FFMPEG = 3; // same code as a missing GL context: a needed tool is missing

// The signal that came in (runner.h: start_session reads it too).
volatile sig_atomic_t& interrupted = runner_interrupted;

void on_signal(int signal_number) { interrupted = signal_number; }

double now_seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// The first executable `name` on PATH, or "" when there is none.
std::string find_on_path(const char* name)
{
    const char* path = getenv("PATH");
    if (!path) return "";
    std::string list = path;
    size_t start = 0;
    while (start <= list.size()) {
        size_t end = list.find(':', start);
        if (end == std::string::npos) end = list.size();
        std::string dir = list.substr(start, end - start);
        if (dir.empty()) dir = ".";
        std::string candidate = dir + "/" + name;
        struct stat st;
        if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
            access(candidate.c_str(), X_OK) == 0)
            return candidate;
        start = end + 1;
    }
    return "";
}

// Catches the signals that end a capture early; the render loop polls `interrupted`. No
// SA_RESTART: a write blocked on the pipe returns EINTR so the loop notices at once.
void install_signal_handlers(struct sigaction* previous)
{
    const int signals[3] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction action;
    memset(&action, 0, sizeof action);
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(signals[i], &action, &previous[i]);
    signal(SIGPIPE, SIG_IGN); // a dead ffmpeg shows as EPIPE from write()
}

void restore_signal_handlers(const struct sigaction* previous)
{
    const int signals[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int i = 0; i < 3; ++i) sigaction(signals[i], &previous[i], nullptr);
}

// What the precalc's progress callback sees: stop when a signal came in.
bool keep_going(int, float, void*) { return !interrupted; }

std::string format_clock(double seconds)
{
    if (!(seconds >= 0) || seconds > 359999) return "--:--";
    int s = int(seconds + 0.5);
    char text[32];
    if (s >= 3600)
        snprintf(text, sizeof text, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
    else
        snprintf(text, sizeof text, "%d:%02d", s / 60, s % 60);
    return text;
}

struct Capture {
    std::string final_path, temp_path, audio_path;
    int pipe_fd = -1;
    pid_t ffmpeg = -1;

    // Stops ffmpeg (if running) and removes the temporary file.
    void abandon()
    {
        if (pipe_fd >= 0) close(pipe_fd);
        pipe_fd = -1;
        if (ffmpeg > 0) {
            kill(ffmpeg, SIGKILL);
            while (waitpid(ffmpeg, nullptr, 0) < 0 && errno == EINTR) {}
        }
        ffmpeg = -1;
        if (!temp_path.empty()) unlink(temp_path.c_str());
        temp_path.clear();
        if (!audio_path.empty()) unlink(audio_path.c_str());
        audio_path.clear();
    }
};

// Writes all of `data` to the pipe. Returns false on error or when a signal interrupted it.
bool write_all(int fd, const unsigned char* data, size_t size)
{
    while (size > 0) {
        if (interrupted) return false;
        ssize_t n = write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data += n;
        size -= size_t(n);
    }
    return true;
}

} // namespace

int command_video(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --scene --size --fps --from --to --out", options))
        return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (!options.has_size) return usage_error("video needs --size WxH");
    if (options.width % 2 || options.height % 2)
        return usage_error("video needs an even width and height (yuv420p)");
    if (options.fps <= 0) return usage_error("video needs --fps N (N > 0)");
    if (options.out.empty()) return usage_error("video needs --out FILE.mp4");
    double from = options.from >= 0 ? options.from : 0.0;
    double to = options.to >= 0 ? options.to : double(intro::duration());
    if (from > to) {
        char text[128];
        snprintf(text, sizeof text, "--from %.3f is after --to %.3f", from, to);
        return usage_error(text);
    }
    long frames = lround((to - from) * options.fps);
    if (frames < 1) return usage_error("the span --from .. --to holds no frame at this --fps");

    // The output: a temporary file beside the final name (same folder, so rename is atomic);
    // a symlink is followed so that it stays a link. ffmpeg's faststart rewrites the file, so
    // a FIFO or a device cannot take an MP4: refused (output_file.h).
    Capture capture;
    std::string problem = output_problem(options.out, true, &capture.final_path);
    if (!problem.empty()) return usage_error(problem);
    std::string temp = capture.final_path + ".XXXXXX.part";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back(0);
    int temp_fd = mkstemps(name.data(), 5);
    if (temp_fd < 0) return usage_error("cannot write " + options.out + ": " + strerror(errno));
    capture.temp_path = name.data();
    fchmod(temp_fd, output_mode()); // the finished file gets ordinary permissions
    close(temp_fd);

    std::string ffmpeg_path = find_on_path("ffmpeg");
    if (ffmpeg_path.empty()) {
        capture.abandon();
        fprintf(stderr, "intro-headless: ffmpeg not found on PATH; install it (apt-get install "
                        "ffmpeg) and run again\n");
        return EXIT_NO_FFMPEG;
    }

    struct sigaction previous[3];
    install_signal_handlers(previous);
    auto finish = [&](int code) {
        if (code != EXIT_OK) capture.abandon();
        restore_signal_handlers(previous);
        return code;
    };

    if (int code = start_session(options, keep_going, nullptr)) {
        if (interrupted) code = 128 + interrupted;
        return finish(code);
    }
    if (interrupted) {
        end_session(options);
        return finish(128 + interrupted);
    }

    // The sound of the span: exactly as long as the frames (the song is rendered by now).
    {
        std::string wav = options.out + ".XXXXXX.wav";
        std::vector<char> wav_name(wav.begin(), wav.end());
        wav_name.push_back(0);
        int wav_fd = mkstemps(wav_name.data(), 4);
        std::string error = std::string("cannot write ") + wav + ": " + strerror(errno);
        if (wav_fd >= 0) {
            close(wav_fd);
            capture.audio_path = wav_name.data();
            int first = song_frame(from),
                count = int(lround(frames / double(options.fps) * SAMPLE_RATE));
            std::vector<short> pcm(size_t(2) * count, 0);
            for (int i = 0; i < count && first + i < soundtrack_frames(); ++i) {
                pcm[2 * i] = soundtrack_pcm()[2 * (first + i)];
                pcm[2 * i + 1] = soundtrack_pcm()[2 * (first + i) + 1];
            }
            if (write_wav(capture.audio_path, pcm.data(), count, error)) error.clear();
        }
        if (!error.empty()) {
            fprintf(stderr, "intro-headless: %s\n", error.c_str());
            end_session(options);
            return finish(EXIT_FAILED);
        }
    }

    // ffmpeg: raw rgb24 in on stdin; BT.709 (HD) matrix, limited range, tagged as such.
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) {
        fprintf(stderr, "intro-headless: pipe: %s\n", strerror(errno));
        end_session(options);
        return finish(EXIT_FAILED);
    }
    fcntl(fds[1], F_SETPIPE_SZ, 1 << 20); // fewer wake-ups per frame; failure is harmless
    char size_text[32], fps_text[32];
    snprintf(size_text, sizeof size_text, "%dx%d", options.width, options.height);
    snprintf(fps_text, sizeof fps_text, "%.6g", double(options.fps));
    const char* ffmpeg_argv[] = {"ffmpeg",
                                 "-hide_banner",
                                 "-loglevel",
                                 "error",
                                 "-nostats",
                                 "-y",
                                 "-f",
                                 "rawvideo",
                                 "-pix_fmt",
                                 "rgb24",
                                 "-video_size",
                                 size_text,
                                 "-framerate",
                                 fps_text,
                                 "-i",
                                 "pipe:0",
                                 "-i",
                                 capture.audio_path.c_str(),
                                 "-map",
                                 "0:v:0",
                                 "-map",
                                 "1:a:0",
                                 "-c:a",
                                 "aac",
                                 "-b:a",
                                 "192k",
                                 "-vf",
                                 "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p",
                                 "-c:v",
                                 "libx264",
                                 "-preset",
                                 "slow",
                                 "-crf",
                                 "18",
                                 "-profile:v",
                                 "high",
                                 "-colorspace",
                                 "bt709",
                                 "-color_primaries",
                                 "bt709",
                                 "-color_trc",
                                 "bt709",
                                 "-color_range",
                                 "tv",
                                 "-movflags",
                                 "+faststart",
                                 "-f",
                                 "mp4",
                                 capture.temp_path.c_str(),
                                 nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
    posix_spawnattr_setpgroup(&attributes, 0);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGHUP);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    pid_t pid = -1;
    int spawned = posix_spawn(&pid, ffmpeg_path.c_str(), &actions, &attributes,
                              const_cast<char* const*>(ffmpeg_argv), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    close(fds[0]);
    capture.pipe_fd = fds[1];
    if (spawned != 0) {
        fprintf(stderr, "intro-headless: cannot start %s: %s\n", ffmpeg_path.c_str(),
                strerror(spawned));
        end_session(options);
        return finish(EXIT_FAILED);
    }
    capture.ffmpeg = pid;

    fprintf(stderr, "video: %ld frames, %dx%d at %s fps, %.3f..%.3f s, %s back end -> %s\n", frames,
            options.width, options.height, fps_text, from, to, backend_name(options.backend),
            options.out.c_str());
    RenderTarget target = gl_render_target(GL_RGBA8, options.width, options.height, false);
    Viewport all = {0, 0, options.width, options.height};
    std::vector<unsigned char> rgb(size_t(options.width) * options.height * 3);
    double start = now_seconds(), last_report = -1;
    bool tty = isatty(2);
    bool ok = true;
    for (long i = 0; i < frames && ok; ++i) {
        if (interrupted) break;
        gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        intro::frame(float(from + double(i) / options.fps), all);
        gl_read_rgb_top_down(options.width, options.height, rgb.data());
        if (!write_all(capture.pipe_fd, rgb.data(), rgb.size())) {
            if (!interrupted)
                fprintf(stderr,
                        "%sintro-headless: ffmpeg stopped taking frames at frame %ld (%s); "
                        "see its messages above\n",
                        tty ? "\n" : "", i, strerror(errno));
            ok = false;
            break;
        }
        double now = now_seconds();
        if (now - last_report >= (tty ? 0.25 : 2.0) || i + 1 == frames) {
            last_report = now;
            double rate = (i + 1) / std::max(now - start, 1e-6);
            // In place on a terminal; one line per report in a log.
            fprintf(stderr, "%svideo: frame %ld/%ld  %.1f fps  %s left%s", tty ? "\r" : "", i + 1,
                    frames, rate, format_clock((frames - i - 1) / rate).c_str(),
                    tty ? "   " : "\n");
        }
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_render_target_free(target);
    end_session(options);
    if (tty) fputc('\n', stderr);
    if (interrupted) {
        fprintf(stderr, "intro-headless: interrupted; removed %s\n", capture.temp_path.c_str());
        return finish(128 + interrupted);
    }
    if (!ok) return finish(EXIT_FAILED);

    // Let ffmpeg flush the encoder and finish the file, then publish it under its final name.
    close(capture.pipe_fd);
    capture.pipe_fd = -1;
    int status = 0;
    pid_t waited;
    while ((waited = waitpid(capture.ffmpeg, &status, 0)) < 0 && errno == EINTR) {
        if (interrupted) break;
    }
    if (interrupted) {
        fprintf(stderr, "intro-headless: interrupted; removed %s\n", capture.temp_path.c_str());
        return finish(128 + interrupted);
    }
    capture.ffmpeg = -1;
    if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "intro-headless: ffmpeg failed (%s %d)\n",
                WIFEXITED(status) ? "exit status" : "signal",
                WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
        return finish(EXIT_FAILED);
    }
    if (rename(capture.temp_path.c_str(), capture.final_path.c_str()) != 0) {
        fprintf(stderr, "intro-headless: cannot rename %s to %s: %s\n", capture.temp_path.c_str(),
                capture.final_path.c_str(), strerror(errno));
        return finish(EXIT_FAILED);
    }
    capture.temp_path.clear();
    unlink(capture.audio_path.c_str());
    capture.audio_path.clear();
    fprintf(stderr, "video: %ld frames in %.1f s\n", frames, now_seconds() - start);
    printf("%s\n", capture.final_path.c_str());
    return finish(EXIT_OK);
}
