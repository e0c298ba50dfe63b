// output.cpp - atomic, in-place writing of the packer's outputs (output.h).
#include "output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

namespace pack {

Bytes to_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

namespace {

struct Target {
    std::string path; // after following links
    bool through = false;
    mode_t mode = 0;
};

mode_t default_mode()
{
    mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
}

std::string dir_of(const std::string& p)
{
    size_t slash = p.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : p.substr(0, slash);
}

Target resolve(const std::string& path)
{
    Target t;
    t.path = path;
    for (int hops = 0; hops < 40; hops++) {
        struct stat st;
        if (lstat(t.path.c_str(), &st) != 0) {
            if (errno != ENOENT) refuse("cannot write %s: %s", path.c_str(), strerror(errno));
            t.mode = default_mode(); // a new file
            return t;
        }
        if (S_ISLNK(st.st_mode)) {
            char buf[PATH_MAX];
            ssize_t n = readlink(t.path.c_str(), buf, sizeof buf - 1);
            if (n < 0) refuse("cannot write %s: %s", path.c_str(), strerror(errno));
            std::string to(buf, (size_t)n);
            t.path = to[0] == '/' ? to : dir_of(t.path) + "/" + to;
            continue;
        }
        if (S_ISDIR(st.st_mode)) refuse("cannot write %s: is a directory", path.c_str());
        if (S_ISREG(st.st_mode))
            t.mode = st.st_mode & 07777;
        else
            t.through = true; // FIFO, character or block device, socket
        return t;
    }
    refuse("cannot write %s: too many levels of symbolic links", path.c_str());
}

bool write_all(int fd, const Bytes& data)
{
    size_t done = 0;
    while (done < data.size()) {
        ssize_t n = write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += (size_t)n;
    }
    return true;
}

struct Temp {
    std::string path, final_path;
};

void remove_temps(const std::vector<Temp>& temps)
{
    for (auto& t : temps) unlink(t.path.c_str());
}

} // namespace

void write_outputs(const std::vector<Output>& outputs)
{
    std::vector<Target> targets;
    for (auto& o : outputs) {
        targets.push_back(resolve(o.path));
        for (size_t i = 0; i + 1 < targets.size(); i++)
            if (targets[i].path == targets.back().path)
                refuse("cannot write %s: it is also another output", o.path.c_str());
    }
    // 1. every regular output into a temporary file beside it
    std::vector<Temp> temps;
    for (size_t i = 0; i < outputs.size(); i++) {
        const Target& t = targets[i];
        if (t.through) continue;
        std::string p = t.path;
        size_t slash = p.find_last_of('/');
        std::string name = slash == std::string::npos ? p : p.substr(slash + 1);
        std::string tmpl = dir_of(p) + "/." + name + ".pack-XXXXXX";
        std::vector<char> buf(tmpl.begin(), tmpl.end());
        buf.push_back(0);
        int fd = mkstemp(buf.data());
        if (fd < 0) {
            int err = errno;
            remove_temps(temps);
            refuse("cannot write %s: %s", outputs[i].path.c_str(), strerror(err));
        }
        temps.push_back({buf.data(), p});
        // fsync: with delayed allocation a full disk may only show here, not at write()
        bool ok = write_all(fd, outputs[i].data) && fchmod(fd, t.mode) == 0 && fsync(fd) == 0;
        int err = errno;
        if (close(fd) != 0 && ok) {
            ok = false;
            err = errno;
        }
        if (!ok) {
            remove_temps(temps);
            refuse("cannot write %s: %s", outputs[i].path.c_str(), strerror(err));
        }
    }
    // 2. FIFOs and devices, written through
    for (size_t i = 0; i < outputs.size(); i++) {
        if (!targets[i].through) continue;
        int fd = open(targets[i].path.c_str(), O_WRONLY | O_NOCTTY);
        bool ok = fd >= 0 && write_all(fd, outputs[i].data);
        int err = errno;
        if (fd >= 0 && close(fd) != 0 && ok) {
            ok = false;
            err = errno;
        }
        if (!ok) {
            remove_temps(temps);
            refuse("cannot write %s: %s", outputs[i].path.c_str(), strerror(err));
        }
    }
    // 3. the renames: each replaces its file at once
    for (size_t i = 0; i < temps.size(); i++)
        if (rename(temps[i].path.c_str(), temps[i].final_path.c_str()) != 0) {
            int err = errno;
            remove_temps(std::vector<Temp>(temps.begin() + (long)i, temps.end()));
            refuse("cannot write %s: %s", temps[i].final_path.c_str(), strerror(err));
        }
}

} // namespace pack
