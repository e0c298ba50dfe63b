#include "platform/edit/story_file.h"
#include <stdio.h>
#include <sys/stat.h>

namespace {

std::string path;
long long modified;

long long modified_ns(const std::string& p)
{
    struct stat s;
    if (stat(p.c_str(), &s) != 0) return -1;
    return (long long)s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec;
}

} // namespace

void story_file_watch(const std::string& p)
{
    path = p;
    modified = modified_ns(path);
}

std::string story_file_poll()
{
    long long m = modified_ns(path);
    if (m == modified || m < 0) return "";
    modified = m;
    fprintf(stderr, "intro-edit: %s changed: the story does not reload yet (rebuild)\n",
            path.c_str());
    return "story: rebuild to see it";
}
