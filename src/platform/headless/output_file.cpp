#include "platform/headless/output_file.h"
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace {

// The temporary file being written, for the signal handler (which may only call async-signal-
// safe functions: it cannot touch a std::string).
char pending_temp[PATH_MAX + 1];
char created_folder[PATH_MAX + 1]; // removed too, if still empty

void remove_pending_and_die(int signal_number)
{
    if (pending_temp[0]) unlink(pending_temp);
    if (created_folder[0]) rmdir(created_folder);
    signal(signal_number, SIG_DFL);
    raise(signal_number); // the exit status says which signal, as if there were no handler
}

// Catches the signals that end a run early, but only where nobody else handles them (video
// installs its own).
void install_cleanup_handlers()
{
    const int signals[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int s : signals) {
        struct sigaction current;
        if (sigaction(s, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
        struct sigaction action;
        memset(&action, 0, sizeof action);
        action.sa_handler = remove_pending_and_die;
        sigemptyset(&action.sa_mask);
        sigaction(s, &action, nullptr);
    }
}

std::string parent_of(const std::string& path)
{
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

// A folder a new file can be created and renamed in.
std::string folder_problem(const std::string& path, const std::string& dir)
{
    struct stat st;
    if (stat(dir.c_str(), &st) != 0)
        return "cannot write " + path + ": folder " + dir + ": " + strerror(errno);
    if (!S_ISDIR(st.st_mode)) return "cannot write " + path + ": " + dir + " is not a folder";
    if (access(dir.c_str(), W_OK | X_OK) != 0)
        return "cannot write " + path + ": folder " + dir + " is not writable";
    return "";
}

bool writes_through(mode_t mode) { return S_ISFIFO(mode) || S_ISCHR(mode); }

} // namespace

unsigned output_mode()
{
    static mode_t mask = [] {
        mode_t m = umask(0);
        umask(m);
        return m;
    }();
    return 0666 & ~mask;
}

std::string output_problem(const std::string& path, bool regular_only, std::string* resolved)
{
    if (path.empty()) return "no output path given";
    std::string target = path;
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) {
        if (errno != ENOENT && errno != ENOTDIR)
            return "cannot write " + path + ": " + strerror(errno);
        if (resolved) *resolved = path;
        return folder_problem(path, parent_of(path));
    }
    if (S_ISLNK(st.st_mode)) {
        char real[PATH_MAX + 1];
        if (!realpath(path.c_str(), real))
            return "cannot write " + path + ": it is a symlink to " +
                   (errno == ENOENT ? std::string("nothing (a missing file)") : strerror(errno));
        target = real;
        if (stat(target.c_str(), &st) != 0)
            return "cannot write " + path + ": " + target + ": " + strerror(errno);
    }
    if (resolved) *resolved = target;
    if (S_ISREG(st.st_mode)) return folder_problem(path, parent_of(target));
    if (S_ISDIR(st.st_mode)) return path + " is a folder; want a file name";
    if (writes_through(st.st_mode)) {
        if (regular_only)
            return "cannot write " + path + ": it is a " +
                   (S_ISFIFO(st.st_mode) ? "FIFO" : "device") +
                   ", and this output needs a "
                   "regular (seekable) file";
        if (access(target.c_str(), W_OK) != 0) return "cannot write " + path + ": not writable";
        return "";
    }
    return "cannot write " + path + ": not a regular file, FIFO or character device";
}

bool output_begin(const std::string& path, OutputFile& out, std::string& error)
{
    out = OutputFile();
    std::string target;
    error = output_problem(path, false, &target);
    if (!error.empty()) return false;
    out.path = target;
    struct stat st;
    if (stat(target.c_str(), &st) == 0 && writes_through(st.st_mode)) {
        // A reader that goes away should be an error message, not a SIGPIPE death.
        struct sigaction current;
        if (sigaction(SIGPIPE, nullptr, &current) == 0 && current.sa_handler == SIG_DFL)
            signal(SIGPIPE, SIG_IGN);
        int fd = open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0 || !(out.file = fdopen(fd, "wb"))) {
            error = "cannot write " + path + ": " + strerror(errno);
            if (fd >= 0) close(fd);
            return false;
        }
        return true;
    }
    std::string temp = target + ".XXXXXX.part";
    if (temp.size() > PATH_MAX) {
        error = "cannot write " + path + ": path too long";
        return false;
    }
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back(0);
    install_cleanup_handlers();
    int fd = mkstemps(name.data(), 5);
    if (fd < 0) {
        error = "cannot write " + path + ": " + strerror(errno);
        return false;
    }
    out.temp = name.data();
    memcpy(pending_temp, name.data(), name.size());
    fchmod(fd, output_mode()); // mkstemp makes 0600; a written file gets the usual permissions
    if (!(out.file = fdopen(fd, "wb"))) {
        error = "cannot write " + path + ": " + strerror(errno);
        close(fd);
        output_abandon(out);
        return false;
    }
    return true;
}

bool output_commit(OutputFile& out, std::string& error)
{
    bool ok = fflush(out.file) == 0 && !ferror(out.file);
    int saved = errno;
    if (ok && !out.temp.empty() && fsync(fileno(out.file)) != 0) ok = false, saved = errno;
    if (fclose(out.file) != 0 && ok) ok = false, saved = errno;
    out.file = nullptr;
    if (ok && !out.temp.empty() && rename(out.temp.c_str(), out.path.c_str()) != 0)
        ok = false, saved = errno;
    if (!ok) {
        error = out.path + ": " + strerror(saved ? saved : EIO);
        output_abandon(out);
        return false;
    }
    out.temp.clear();
    pending_temp[0] = 0;
    return true;
}

void output_abandon(OutputFile& out)
{
    if (out.file) fclose(out.file);
    out.file = nullptr;
    if (!out.temp.empty()) unlink(out.temp.c_str());
    out.temp.clear();
    pending_temp[0] = 0;
}

void output_created_folder(const std::string& dir)
{
    if (dir.size() > PATH_MAX) return;
    memcpy(created_folder, dir.c_str(), dir.size() + 1);
    install_cleanup_handlers();
}
