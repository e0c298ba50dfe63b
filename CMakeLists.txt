# One CMakeLists.txt for every target. The native configure (tools/build does it in build/)
# builds the Linux runner, the host tools and the tests, and configures this same file a second
# time with the MinGW toolchain (build/win32/) for the Win32 exes. Outputs land in build/:
#   intro.exe              the exe a person double-clicks (packed once the packer exists)
#   intro-unpacked.exe     the linked ship exe (the unpacked fallback of the compo package)
#   intro-test.exe         the test variant (adds /capture), and intro-test-unpacked.exe
#   intro-headless         the native runner (EGL / OSMesa)
cmake_minimum_required(VERSION 3.20)
project(intro C CXX)
if(CMAKE_SYSTEM_NAME STREQUAL "Windows")
    enable_language(RC) # the fallback exe's manifest
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_program(PYTHON3 python3 REQUIRED)
# Host-side test scripts run on Debian's python3: numpy, PIL and pefile come from its packages.
set(HOST_PYTHON /usr/bin/python3)

# ---- sources, by stage of the data's way ------------------------------------------------------
# The core: no platform header anywhere in these folders.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/src/core/*.cpp
    ${CMAKE_SOURCE_DIR}/src/gl/*.cpp
    ${CMAKE_SOURCE_DIR}/src/content/*.cpp
    ${CMAKE_SOURCE_DIR}/src/precompute/*.cpp
    ${CMAKE_SOURCE_DIR}/src/animation/*.cpp
    ${CMAKE_SOURCE_DIR}/src/render/*.cpp
    ${CMAKE_SOURCE_DIR}/src/scenes/*.cpp
    ${CMAKE_SOURCE_DIR}/src/audio/*.cpp)
# The test scenes: compiled only into variants with INTRO_EXTRA_SCENES=1.
file(GLOB EXTRA_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/scenes/extra/*.cpp)
# What the exe has instead of a C runtime (platform independent, unit-tested natively).
file(GLOB RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/runtime/*.cpp)
file(GLOB SHADER_FILES CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
    ${CMAKE_SOURCE_DIR}/shaders/*.comp ${CMAKE_SOURCE_DIR}/shaders/*.glsl)

file(GLOB GLSLMIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/glslmin_lib/*.py)

# Generates ${dir}/shaders.h from shaders/: readable (comments and blank space stripped) or
# minified, and beside it glslmin's sidecar ${dir}/shaders.json (per shader: bytes with includes
# resolved, embedded bytes and text, C identifier), which the size ledger reads. A copy of the
# sidecar goes to the optional third argument or, for a Win32 exe (dir gen-<target>), to
# ${INTRO_OUTPUT_DIR}/<target>.shaders.json, beside the exe, so that no tool needs to know
# CMake's internal folders. Generated files live in the build tree only.
function(intro_shader_header dir minified)
    set(header ${dir}/shaders.h)
    set(sizes ${dir}/shaders.json)
    set(tool ${CMAKE_SOURCE_DIR}/tools/glslmin)
    if(minified)
        # the renderer binds samplers and images by binding point, never by name
        set(mode --rename-bound)
    else()
        set(mode --readable)
    endif()
    set(copy)
    if(ARGC GREATER 2)
        set(copy ${ARGV2})
    elseif(INTRO_OUTPUT_DIR AND CMAKE_SYSTEM_NAME STREQUAL "Windows")
        get_filename_component(leaf ${dir} NAME)
        if(leaf MATCHES "^gen-(.+)$")
            set(copy ${INTRO_OUTPUT_DIR}/${CMAKE_MATCH_1}.shaders.json)
        endif()
    endif()
    set(copy_command)
    if(copy)
        set(copy_command COMMAND ${CMAKE_COMMAND} -E copy ${sizes} ${copy})
    endif()
    add_custom_command(OUTPUT ${header} ${sizes} ${copy}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
        COMMAND ${PYTHON3} ${tool} --format header ${mode} -o ${header} --sizes ${sizes}
                ${SHADER_FILES}
        ${copy_command}
        # (the shaders include src/config.h for the look's switches: a change there regenerates them)
        DEPENDS ${SHADER_FILES} ${CMAKE_SOURCE_DIR}/src/config.h ${tool} ${GLSLMIN_SOURCES}
        COMMENT "Embedding shaders (${dir})")
endfunction()

# Generates ${dir}/story_data.h from the story's text (tools/storyc): the keyframes, the
# direction's events, the beats, the walk and the credits. Like the shaders, build tree only.
function(intro_story_header dir)
    set(story ${CMAKE_SOURCE_DIR}/src/animation/story.txt)
    add_custom_command(OUTPUT ${dir}/story_data.h
        COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
        COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/tools/storyc ${story} -o ${dir}/story_data.h
        DEPENDS ${story} ${CMAKE_SOURCE_DIR}/tools/storyc ${CMAKE_SOURCE_DIR}/tools/lib/story_text.py
        COMMENT "Compiling the story (${dir})")
endfunction()

# The song: tools/songc compiles src/audio/song/intro.song into gen-song/song_data.h (and the
# raw stream, song.bin, for the size ledger). Generated in the build tree only.
set(SONG_TEXT ${CMAKE_SOURCE_DIR}/src/audio/song/intro.song)
set(SONG_DIR ${CMAKE_BINARY_DIR}/gen-song)
set(SONG_HEADER ${SONG_DIR}/song_data.h)
add_custom_command(OUTPUT ${SONG_HEADER} ${SONG_DIR}/song.bin
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SONG_DIR}
    COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/tools/songc ${SONG_TEXT} -o ${SONG_HEADER}
            --bin ${SONG_DIR}/song.bin
    DEPENDS ${SONG_TEXT} ${CMAKE_SOURCE_DIR}/tools/songc ${CMAKE_SOURCE_DIR}/src/audio/synth_params.h
            ${CMAKE_SOURCE_DIR}/src/content/tempo.h
    COMMENT "Compiling the song")

# intro_variant(NAME target KIND win32-exe|library SHADERS minified|readable [ORDINARY]
#               [SWITCHES ...])
# The one way a build of the intro is made: the core (plus the test scenes where
# INTRO_EXTRA_SCENES=1), the embedded shaders in the form asked for, and the switches of
# src/config.h, each independent. A win32-exe also gets the runtime and the Win32 platform;
# a library is what the native runner and the tests link. ORDINARY (win32-exe): linked as a
# plain exe is, not for size: relocations, ASLR, DEP, a manifest (the compo package's fallback).
function(intro_variant)
    cmake_parse_arguments(V "ORDINARY" "NAME;KIND;SHADERS" "SWITCHES" ${ARGN})
    set(gen ${CMAKE_BINARY_DIR}/gen-${V_NAME})
    if(V_SHADERS STREQUAL "minified")
        intro_shader_header(${gen} TRUE)
    elseif(V_SHADERS STREQUAL "readable")
        intro_shader_header(${gen} FALSE)
    else()
        message(FATAL_ERROR "intro_variant(${V_NAME}): SHADERS must be minified or readable")
    endif()
    intro_story_header(${gen})
    set(sources ${CORE_SOURCES} ${gen}/shaders.h ${gen}/story_data.h ${SONG_HEADER})
    if("INTRO_EXTRA_SCENES=1" IN_LIST V_SWITCHES)
        list(APPEND sources ${EXTRA_SCENE_SOURCES})
    endif()
    if(V_KIND STREQUAL "win32-exe")
        set(link_flags ${LINK_FLAGS})
        if(V_ORDINARY)
            set(link_flags ${ORDINARY_LINK_FLAGS})
            list(APPEND sources ${CMAKE_SOURCE_DIR}/src/platform/win32/fallback/fallback.rc)
        endif()
        add_executable(${V_NAME} WIN32 ${sources} ${RUNTIME_SOURCES}
            ${CMAKE_SOURCE_DIR}/src/platform/win32/main.cpp
            ${CMAKE_SOURCE_DIR}/src/platform/win32/crt.cpp
            ${CMAKE_SOURCE_DIR}/src/platform/win32/sound.cpp)
        target_include_directories(${V_NAME} PRIVATE ${CMAKE_SOURCE_DIR}/src
            ${CMAKE_SOURCE_DIR}/shaders ${gen} ${CMAKE_BINARY_DIR}/glm-only ${SONG_DIR})
        target_compile_definitions(${V_NAME} PRIVATE ${V_SWITCHES})
        target_compile_options(${V_NAME} PRIVATE ${SIZE_FLAGS})
        target_link_options(${V_NAME} PRIVATE ${link_flags}
            -Wl,-Map,${INTRO_OUTPUT_DIR}/${V_NAME}.map)
        target_link_libraries(${V_NAME} PRIVATE kernel32 user32 gdi32 opengl32 winmm)
        set_target_properties(${V_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${INTRO_OUTPUT_DIR})
        if(NOT V_ORDINARY)
            # ld writes a relocation table for any image with exports (the hybrid-GPU DWORDs of
            # src/platform/win32/main.cpp), --disable-reloc-section notwithstanding. The image
            # has a fixed base and needs none: the table goes (the packer would drop it too).
            # objcopy stamps a PE it rewrites with the time unless SOURCE_DATE_EPOCH says
            # otherwise: 0, as the linker's --no-insert-timestamp.
            add_custom_command(TARGET ${V_NAME} POST_BUILD
                COMMAND ${CMAKE_COMMAND} -E env SOURCE_DATE_EPOCH=0
                        ${CMAKE_OBJCOPY} -R .reloc $<TARGET_FILE:${V_NAME}>
                VERBATIM)
        endif()
    elseif(V_KIND STREQUAL "library")
        add_library(${V_NAME} STATIC ${sources})
        target_include_directories(${V_NAME} PUBLIC ${CMAKE_SOURCE_DIR}/src
            ${CMAKE_SOURCE_DIR}/shaders ${gen} ${SONG_DIR})
        target_compile_definitions(${V_NAME} PUBLIC ${V_SWITCHES})
        # The synth's threads (audio/workers.h) natively: std::thread. The float maths: the
        # portable ones, whatever the CPU (src/platform/native/portable_math.cpp).
        target_link_libraries(${V_NAME} PUBLIC intro_workers intro_portable_math)
        target_compile_options(${V_NAME} PRIVATE ${WARNINGS} ${PORTABLE_FP})
    else()
        message(FATAL_ERROR "intro_variant(${V_NAME}): KIND must be win32-exe or library")
    endif()
endfunction()

# The switches of the builds that a person or a test reads from (src/config.h).
set(HOST_SWITCHES INTRO_LOG=1 INTRO_HOST_GL=1 INTRO_EXTRA_SCENES=1 INTRO_STATS=1)

if(CMAKE_SYSTEM_NAME STREQUAL "Windows")
    # ==== Win32 exes (configured from the native build, see ExternalProject below) ===========
    if(NOT INTRO_OUTPUT_DIR)
        set(INTRO_OUTPUT_DIR ${CMAKE_BINARY_DIR})
    endif()
    # GLM alone on the include path: adding /usr/include would pull glibc headers in.
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/glm-only)
    file(CREATE_LINK /usr/include/glm ${CMAKE_BINARY_DIR}/glm-only/glm SYMBOLIC)

    set(SIZE_FLAGS
        -Os -ffast-math -fno-exceptions -fno-rtti -fno-asynchronous-unwind-tables
        -fno-unwind-tables -fno-threadsafe-statics -fno-use-cxa-atexit -fno-stack-protector
        -mno-stack-arg-probe -mpreferred-stack-boundary=2 -fomit-frame-pointer -fno-ident
        -ffunction-sections -fdata-sections -fno-tree-loop-distribute-patterns
        -fno-builtin-memset -Wall -Wundef -Wno-missing-field-initializers)
    # No time stamp (ld's default is the link time): the same source gives the same bytes, so
    # the size ledger's raw-LZMA reference of the unpacked exe does not move between builds.
    set(LINK_FLAGS
        -nostdlib -s -Wl,-e,_entry@0 -Wl,--subsystem,windows -Wl,--gc-sections -Wl,--no-insert-timestamp
        -Wl,--disable-dynamicbase -Wl,--image-base,0x400000 -Wl,--disable-reloc-section
        # The whole stack committed up front: frames are not probed (-mno-stack-arg-probe).
        -Xlinker --stack -Xlinker 0x200000,0x200000)
    # The fallback: the same code linked as an ordinary exe (antivirus tools flag packed exes
    # with fixed bases and no relocations; this one is not size-judged).
    set(ORDINARY_LINK_FLAGS
        -nostdlib -s -Wl,-e,_entry@0 -Wl,--subsystem,windows -Wl,--gc-sections -Wl,--no-insert-timestamp
        -Wl,--dynamicbase -Wl,--nxcompat
        -Xlinker --stack -Xlinker 0x200000,0x200000)

    # The compo exe, and the same build with /capture: the Wine tests check what the compo runs.
    intro_variant(NAME intro-unpacked KIND win32-exe SHADERS minified)
    intro_variant(NAME intro-test-unpacked KIND win32-exe SHADERS minified SWITCHES INTRO_CAPTURE=1 INTRO_LOG=1)
    intro_variant(NAME intro-fallback KIND win32-exe SHADERS minified ORDINARY)
    return()
endif()

# ==== native: runner, host tools, tests ===========================================================
include(ExternalProject)
include(CTest)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(WARNINGS -Wall -Wextra -Wundef -Wno-missing-field-initializers)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
find_package(Threads REQUIRED)
add_library(intro_workers STATIC ${CMAKE_SOURCE_DIR}/src/platform/native/workers.cpp)
target_include_directories(intro_workers PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(intro_workers PUBLIC Threads::Threads)

# A frame must not depend on the CPU that rendered it (issue 23). No contraction of a * b + c
# into an FMA where a build targets a CPU that has one (-march=native), and every float maths
# function of the core taken from portable_math.cpp instead of glibc's libm, whose versions
# are picked at load time by the CPU's features: the linker redirects the core's calls
# (--wrap=sinf makes a reference to sinf one to __wrap_sinf), the shared libraries' own calls
# (Mesa's) stay glibc's. tests/golden/portable_maths.py checks that no binary kept one.
set(PORTABLE_FP -ffp-contract=off)
set(PORTABLE_MATH_FUNCTIONS sinf cosf sincosf tanf asinf acosf atanf atan2f expf exp2f logf log2f powf)
add_library(intro_portable_math STATIC ${CMAKE_SOURCE_DIR}/src/platform/native/portable_math.cpp)
target_compile_options(intro_portable_math PRIVATE ${WARNINGS} ${PORTABLE_FP})
foreach(function ${PORTABLE_MATH_FUNCTIONS})
    target_link_options(intro_portable_math INTERFACE "LINKER:--wrap=${function}")
endforeach()

# The core for the runner and the tests (readable shaders, diagnostics, the test scenes), and a
# second copy with the compo exe's minified shaders behind intro-headless-minified, which
# proves the minifier changes no frame.
intro_variant(NAME intro_core KIND library SHADERS readable SWITCHES ${HOST_SWITCHES})
intro_variant(NAME intro_core_minified KIND library SHADERS minified SWITCHES ${HOST_SWITCHES})

file(GLOB HEADLESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/platform/headless/*.cpp)
foreach(variant "" "-minified")
    string(REPLACE "-" "_" suffix "${variant}")
    add_executable(intro-headless${variant} ${HEADLESS_SOURCES})
    target_link_libraries(intro-headless${variant} PRIVATE intro_core${suffix} PkgConfig::EGL
        PkgConfig::OSMESA PNG::PNG)
    target_compile_options(intro-headless${variant} PRIVATE ${WARNINGS} ${PORTABLE_FP})
endforeach()

# ---- build/intro-edit: the live edit mode (issue 18, src/platform/edit) ----------------------
# The host core with INTRO_EDIT=1 (programs from disk, reloaded), a window, input and sound
# through SDL2. shader_table.h pairs each embedded stage text with its file name, so that the
# program a pass asks for can be read from the file the maker edits.
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
intro_variant(NAME intro_core_edit KIND library SHADERS readable
    SWITCHES ${HOST_SWITCHES} INTRO_EDIT=1)
set(EDIT_TABLE "// Generated by CMakeLists.txt: each embedded stage and its file.\n")
foreach(file ${SHADER_FILES})
    get_filename_component(leaf ${file} NAME)
    if(NOT leaf MATCHES "\\.glsl$")
        string(REPLACE "." "_" id ${leaf})
        string(APPEND EDIT_TABLE "    {\"${leaf}\", shader_${id}},\n")
    endif()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/gen-intro_core_edit/shader_table.h CONTENT "${EDIT_TABLE}")
file(GLOB EDIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/platform/edit/*.cpp)
add_executable(intro-edit ${EDIT_SOURCES} ${CMAKE_SOURCE_DIR}/src/platform/headless/image.cpp
    ${CMAKE_SOURCE_DIR}/src/platform/headless/output_file.cpp)
target_link_libraries(intro-edit PRIVATE intro_core_edit PkgConfig::SDL2 PNG::PNG)
# The story reloads through storyc and this C++ compiler (src/platform/edit/story_file.cpp),
# with the core's switches.
list(JOIN HOST_SWITCHES " -D" EDIT_FLAGS)
target_compile_definitions(intro-edit PRIVATE INTRO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    INTRO_PYTHON="${PYTHON3}" INTRO_CXX="${CMAKE_CXX_COMPILER}"
    INTRO_EDIT_FLAGS="-D${EDIT_FLAGS} -DINTRO_EDIT=1")
target_link_libraries(intro-edit PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(intro-edit PRIVATE ${WARNINGS})

# ---- the Win32 exes: this file again, with the MinGW toolchain -------------------------------
ExternalProject_Add(win32
    SOURCE_DIR ${CMAKE_SOURCE_DIR}
    BINARY_DIR ${CMAKE_BINARY_DIR}/win32
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/tools/mingw-i686.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel -DINTRO_OUTPUT_DIR=${CMAKE_BINARY_DIR}
               -DPYTHON3=${PYTHON3}
    BUILD_ALWAYS TRUE
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${CMAKE_BINARY_DIR}/intro-unpacked.exe ${CMAKE_BINARY_DIR}/intro-test-unpacked.exe
                     ${CMAKE_BINARY_DIR}/intro-fallback.exe
                     ${CMAKE_BINARY_DIR}/intro-unpacked.map ${CMAKE_BINARY_DIR}/intro-test-unpacked.map)

# ---- the final exes: packed by our own packer (tools/pack) --------------------------------------
# build/intro.exe and build/intro-test.exe are the packed ones; the linked ones stay beside them
# as *-unpacked.exe (the compo package's fallback: antivirus tools flag packed intros).
include(${CMAKE_SOURCE_DIR}/tools/pack/pack.cmake)
intro_pack(${CMAKE_BINARY_DIR}/intro-unpacked.exe ${CMAKE_BINARY_DIR}/intro.exe
           ${CMAKE_BINARY_DIR}/intro-unpacked.map DEPENDS win32)
intro_pack(${CMAKE_BINARY_DIR}/intro-test-unpacked.exe ${CMAKE_BINARY_DIR}/intro-test.exe
           ${CMAKE_BINARY_DIR}/intro-test-unpacked.map DEPENDS win32)

# ---- tests: each area registers its own, next to its code (tests/tests.cmake lists them) -----------
include(${CMAKE_SOURCE_DIR}/tests/tests.cmake)
