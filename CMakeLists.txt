# One CMakeLists.txt for every target. The native configure (tools/build does it in build/)
# builds the Linux runner, the host tools and the tests, and configures this same file a second
# time with the MinGW toolchain (build/win32/) for the Win32 exes. Outputs land in build/:
#   intro.exe              the exe a person double-clicks (packed once the packer exists)
#   intro-unpacked.exe     the linked ship exe (the unpacked fallback of the compo package)
#   intro-test.exe         the test variant (adds /capture), and intro-test-unpacked.exe
#   intro-headless         the native runner (EGL / OSMesa)
cmake_minimum_required(VERSION 3.20)
project(intro C CXX)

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
    ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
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
        DEPENDS ${SHADER_FILES} ${tool} ${GLSLMIN_SOURCES}
        COMMENT "Embedding shaders (${dir})")
endfunction()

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
    set(LINK_FLAGS
        -nostdlib -s -Wl,-e,_entry@0 -Wl,--subsystem,windows -Wl,--gc-sections
        -Wl,--disable-dynamicbase -Wl,--image-base,0x400000 -Wl,--disable-reloc-section
        # The whole stack committed up front: frames are not probed (-mno-stack-arg-probe).
        -Xlinker --stack -Xlinker 0x200000,0x200000)

    function(intro_exe name defines)
        set(gen ${CMAKE_BINARY_DIR}/gen-${name})
        list(FIND defines "INTRO_SHIP=1" ship_index)
        if(ship_index GREATER -1)
            intro_shader_header(${gen} TRUE)
        else()
            intro_shader_header(${gen} FALSE)
        endif()
        add_executable(${name} WIN32 ${CORE_SOURCES} ${RUNTIME_SOURCES}
            ${CMAKE_SOURCE_DIR}/src/platform/win32/main.cpp
            ${CMAKE_SOURCE_DIR}/src/platform/win32/crt.cpp ${gen}/shaders.h)
        target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${gen}
            ${CMAKE_BINARY_DIR}/glm-only)
        target_compile_definitions(${name} PRIVATE ${defines})
        target_compile_options(${name} PRIVATE ${SIZE_FLAGS})
        target_link_options(${name} PRIVATE ${LINK_FLAGS}
            -Wl,-Map,${INTRO_OUTPUT_DIR}/${name}.map)
        target_link_libraries(${name} PRIVATE kernel32 user32 gdi32 opengl32)
        set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${INTRO_OUTPUT_DIR})
    endfunction()
    intro_exe(intro-unpacked "INTRO_SHIP=1")
    intro_exe(intro-test-unpacked "INTRO_CAPTURE=1")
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

# The core, once, for the runner and the tests alike (readable shaders, as config.h says for
# non-ship builds). A second copy with the ship build's minified shaders backs
# intro-headless-minified, which proves the minifier changes no frame.
function(intro_core_library name gen_dir minified)
    intro_shader_header(${gen_dir} ${minified})
    add_library(${name} STATIC ${CORE_SOURCES} ${gen_dir}/shaders.h)
    target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${gen_dir})
    target_compile_definitions(${name} PUBLIC INTRO_HEADLESS=1)
    target_compile_options(${name} PRIVATE ${WARNINGS})
endfunction()
intro_core_library(intro_core ${CMAKE_BINARY_DIR}/gen FALSE)
intro_core_library(intro_core_minified ${CMAKE_BINARY_DIR}/gen-minified TRUE)

file(GLOB HEADLESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/platform/headless/*.cpp)
foreach(variant "" "-minified")
    string(REPLACE "-" "_" suffix "${variant}")
    add_executable(intro-headless${variant} ${HEADLESS_SOURCES})
    target_link_libraries(intro-headless${variant} PRIVATE intro_core${suffix} PkgConfig::EGL
        PkgConfig::OSMESA PNG::PNG)
    target_compile_options(intro-headless${variant} PRIVATE ${WARNINGS})
endforeach()

# Unit tests: the core's helpers and the runtime replacements, against libm. Tests that need GL
# create a headless context through the runner's back end (tests/unit/gl_context.h).
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*.cpp)
add_executable(unit-tests ${UNIT_TEST_SOURCES} ${RUNTIME_SOURCES}
    ${CMAKE_SOURCE_DIR}/src/platform/headless/backend.cpp)
target_link_libraries(unit-tests PRIVATE intro_core GTest::gtest_main PkgConfig::EGL PkgConfig::OSMESA)
set_target_properties(unit-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(unit-tests DISCOVERY_TIMEOUT 60)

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
                     ${CMAKE_BINARY_DIR}/intro-unpacked.map ${CMAKE_BINARY_DIR}/intro-test-unpacked.map)

# ---- the final exes: packed by our own packer (tools/pack) --------------------------------------
# build/intro.exe and build/intro-test.exe are the packed ones; the linked ones stay beside them
# as *-unpacked.exe (the compo package's fallback: antivirus tools flag packed intros).
include(${CMAKE_SOURCE_DIR}/tools/pack/pack.cmake)
intro_pack(${CMAKE_BINARY_DIR}/intro-unpacked.exe ${CMAKE_BINARY_DIR}/intro.exe
           ${CMAKE_BINARY_DIR}/intro-unpacked.map DEPENDS win32)
intro_pack(${CMAKE_BINARY_DIR}/intro-test-unpacked.exe ${CMAKE_BINARY_DIR}/intro-test.exe
           ${CMAKE_BINARY_DIR}/intro-test-unpacked.map DEPENDS win32)

# ---- tests beyond the unit tests ----------------------------------------------------------------
include(${CMAKE_SOURCE_DIR}/tests/tests.cmake)
