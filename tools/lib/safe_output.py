"""Writing a tool's output file without costing what was at the path (issue 16), for the Python
build tools (tools/storyc, tools/songc; tools/glslmin has the same rules in its own cli.py).

write(path, data) puts the bytes at `path` so that a failure or an interruption leaves what was
there, and the path stays what it was:
  - nothing there, or a regular file: a temporary file in the same folder, flushed and renamed
    over the name when complete; a new file gets the umask's mode (0666 & ~umask), a replaced
    one keeps its mode;
  - a symlink: the same at the file it points to (the link stays a link; a link to nothing is
    refused);
  - a FIFO or a character device (/dev/null, /dev/stdout): written through, as a shell's `>`
    would; renaming over it would destroy it (as root, /dev/null itself);
  - anything else (a folder, a socket, a block device): refused.
Raises OSError with strerror and filename set, which the tools print as one line."""
import errno
import os
import stat
import tempfile


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write(path, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    try:
        st = os.stat(path)  # follows a symlink: what would be written
    except FileNotFoundError:
        if os.path.islink(path):
            raise OSError(errno.ENOENT, "a symlink to nothing", path) from None
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):
        if stat.S_ISFIFO(st.st_mode) or stat.S_ISCHR(st.st_mode):
            with open(path, "wb") as f:
                f.write(data)
            return
        raise OSError(errno.EISDIR if stat.S_ISDIR(st.st_mode) else errno.EINVAL,
                      "is a folder" if stat.S_ISDIR(st.st_mode) else
                      "not a regular file, FIFO or character device", path)
    target = os.path.realpath(path) if os.path.islink(path) else path
    mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
    folder = os.path.dirname(os.path.abspath(target))
    try:
        fd, temp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(target) + ".",
                                    suffix=".part")
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
            os.fchmod(f.fileno(), mode)
        os.replace(temp, target)
    except OSError as e:
        _remove(temp)
        raise OSError(e.errno, e.strerror, path) from None
    except BaseException:  # an interruption (KeyboardInterrupt) leaves no temporary file
        _remove(temp)
        raise


def _remove(path):
    try:
        os.unlink(path)
    except OSError:
        pass
