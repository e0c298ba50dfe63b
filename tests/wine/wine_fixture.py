#!/usr/bin/python3
"""Wine test fixture: `setup BUILD` starts Xvfb on a free display and makes one 32-bit Wine
prefix for the whole test run (wineboot takes ~10 s, so once per run, not per test);
`cleanup BUILD` stops both. The state lives in BUILD/wine/ for the tests to read (wine_env)."""
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "lib"))
import test_time  # noqa: E402  (time limits scaled by the machine's load)


def state_dir(build):
    return os.path.join(os.path.abspath(build), "wine")


def wine_env(build):
    """The environment a Wine test runs the exe in."""
    state = state_dir(build)
    with open(os.path.join(state, "display")) as f:
        display = f.read().strip()
    env = dict(os.environ)
    env.update(DISPLAY=display, WINEPREFIX=os.path.join(state, "prefix"), WINEARCH="win32",
               WINEDEBUG="-all", MESA_GL_VERSION_OVERRIDE="4.6", MESA_GLSL_VERSION_OVERRIDE="460",
               LIBGL_ALWAYS_SOFTWARE="1")
    # llvmpipe held to the code every x86-64 CPU runs, as the runner holds it (its
    # backend.cpp): what the exe draws then does not depend on this machine's FMA or AVX2.
    if "GALLIUM_OVERRIDE_CPU_CAPS" not in env:
        env.update(GALLIUM_OVERRIDE_CPU_CAPS="sse4.1", LP_NATIVE_VECTOR_WIDTH="128")
    return env


def setup(build):
    state = state_dir(build)
    cleanup(build)
    os.makedirs(state, exist_ok=True)
    number = next(n for n in range(90, 200) if not os.path.exists(f"/tmp/.X11-unix/X{n}")
                  and not os.path.exists(f"/tmp/.X{n}-lock"))
    xvfb = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    for _ in range(100):
        if os.path.exists(f"/tmp/.X11-unix/X{number}"):
            break
        time.sleep(0.1)
    else:
        sys.exit("Xvfb did not start")
    with open(os.path.join(state, "xvfb.pid"), "w") as f:
        f.write(str(xvfb.pid))
    with open(os.path.join(state, "display"), "w") as f:
        f.write(f":{number}")
    env = wine_env(build)
    t0 = time.time()
    result = subprocess.run(["wineboot", "-i"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=test_time.scaled(300))
    subprocess.run(["wineserver", "-w"], env=env, timeout=test_time.scaled(120))
    if result.returncode != 0:
        sys.exit(f"wineboot failed:\n{result.stdout}")
    print(f"Xvfb on :{number}, Wine prefix ready in {time.time() - t0:.1f} s")


def cleanup(build):
    state = state_dir(build)
    pid_file = os.path.join(state, "xvfb.pid")
    if os.path.exists(os.path.join(state, "display")):
        subprocess.run(["wineserver", "-k"], env=wine_env(build), stderr=subprocess.DEVNULL)
    if os.path.exists(pid_file):
        with open(pid_file) as f:
            pid = int(f.read())
        try:
            os.killpg(pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        os.remove(pid_file)
    if os.path.isdir(state):
        shutil.rmtree(state, ignore_errors=True)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("setup", "cleanup"):
        sys.exit("usage: wine_fixture.py setup|cleanup BUILD_DIR")
    (setup if sys.argv[1] == "setup" else cleanup)(sys.argv[2])
