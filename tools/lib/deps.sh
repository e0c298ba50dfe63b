# Installs what the build and the tests need, only what is missing; quiet when all is there.
# Sourced by tools/build and tools/test. Debian/Ubuntu (apt-get); sudo when not root.

INTRO_PACKAGES=(
    cmake ninja-build g++ pkg-config                  # native build
    g++-mingw-w64-i686 libglm-dev                     # the Win32 exe (GLM header-only)
    libegl-dev libosmesa6-dev libgl-dev libgl1-mesa-dri libpng-dev  # headless runner (Mesa llvmpipe)
    libgtest-dev googletest glslang-tools             # unit tests, offline shader compiles
    python3 python3-numpy python3-pil python3-pefile python3-xlib  # test scripts: images, PE, X11 events
    xz-utils liblzma-dev nasm ffmpeg zip              # size ledger, packer (xz figures), stub, video, package
    xvfb xdotool x11-utils imagemagick                # Wine tests: display, keys, screenshots
    libsdl2-dev                                       # build/intro-edit: window, input, sound
    wine wine32 libgl1:i386 libgl1-mesa-dri:i386      # 32-bit Wine with Mesa
    qemu-user                                         # golden_cpu_variants: a frame on an emulated CPU
)

intro_missing_packages() {
    local missing=() p
    for p in "${INTRO_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    echo "${missing[@]}"
}

intro_install_deps() {
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    if ! dpkg --print-foreign-architectures | grep -qx i386; then
        echo "deps: adding the i386 architecture (32-bit Wine)"
        $sudo dpkg --add-architecture i386
        INTRO_APT_UPDATED=""
    fi
    local missing
    missing=$(intro_missing_packages)
    [ -z "$missing" ] && return 0
    echo "deps: installing $missing"
    if [ -z "${INTRO_APT_UPDATED:-}" ]; then
        $sudo apt-get update -qq >/dev/null || { echo "deps: apt-get update failed" >&2; return 1; }
        INTRO_APT_UPDATED=1
    fi
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing \
        >/tmp/intro-apt.log 2>&1 || { echo "deps: apt-get install failed, see /tmp/intro-apt.log" >&2; tail -20 /tmp/intro-apt.log >&2; return 1; }
    missing=$(intro_missing_packages)
    if [ -n "$missing" ]; then
        echo "deps: still missing after install: $missing" >&2
        return 1
    fi
}
