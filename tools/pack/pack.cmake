# tools/pack/pack.cmake - the intro packer, included from the top-level native
# CMakeLists.txt.  Defines:
#   pack              native packer, ${CMAKE_BINARY_DIR}/pack
#   pack_unit_tests   GoogleTest: decoder round trips, x86 filter symmetry
#   pack_fixtures     Win32 test programs (tests/pack/fixtures) for the Wine tests
#   intro_pack(IN OUT MAP)  custom command OUT <- pack IN --map MAP, with OUT.report.txt
#                           and the JSON sidecar OUT.pack.json (read by tools/lib/size_ledger.py)
# Tests: tests/pack/pack.cmake (pack_unit, pack_cli, pack_wine). HOST_PYTHON (set by the
# top-level CMakeLists) is Debian's python3, whose python3-pefile tools/lib/deps.sh installs.
find_program(PACK_MINGW_GCC i686-w64-mingw32-gcc REQUIRED)  # the Win32 test fixtures
find_program(PACK_NASM nasm REQUIRED)
find_package(GTest REQUIRED)

set(PACK_SRC_DIR ${CMAKE_CURRENT_LIST_DIR})
set(PACK_TEST_DIR ${CMAKE_CURRENT_LIST_DIR}/../../tests/pack)
get_filename_component(PACK_TEST_DIR ${PACK_TEST_DIR} ABSOLUTE)
set(PACK_GEN_DIR ${CMAKE_BINARY_DIR}/pack_gen)

# stage 2 (stage2.asm, the decoder) and stage 1 (stage1.asm, which unpacks
# stage 2): both nasm flat binaries, position-independent, parameters after a
# magic that pack fills in.
foreach(stage stage1 stage2)
    add_custom_command(
        OUTPUT ${PACK_GEN_DIR}/pack_${stage}.bin
        COMMAND ${CMAKE_COMMAND} -E make_directory ${PACK_GEN_DIR}
        COMMAND ${PACK_NASM} -f bin -o ${PACK_GEN_DIR}/pack_${stage}.bin ${PACK_SRC_DIR}/${stage}.asm
        DEPENDS ${PACK_SRC_DIR}/${stage}.asm
        COMMENT "pack: building the stub (${stage})"
        VERBATIM)
endforeach()
add_custom_command(
    OUTPUT ${PACK_GEN_DIR}/pack_stage2.h ${PACK_GEN_DIR}/pack_stage1.h
    COMMAND ${CMAKE_COMMAND} -DIN=${PACK_GEN_DIR}/pack_stage2.bin -DOUT=${PACK_GEN_DIR}/pack_stage2.h
            -DNAME=pack_stub_bin -P ${PACK_SRC_DIR}/bin2h.cmake
    COMMAND ${CMAKE_COMMAND} -DIN=${PACK_GEN_DIR}/pack_stage1.bin -DOUT=${PACK_GEN_DIR}/pack_stage1.h
            -DNAME=pack_stage1_bin -P ${PACK_SRC_DIR}/bin2h.cmake
    DEPENDS ${PACK_GEN_DIR}/pack_stage2.bin ${PACK_GEN_DIR}/pack_stage1.bin ${PACK_SRC_DIR}/bin2h.cmake
    VERBATIM)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PACK_LZMA REQUIRED IMPORTED_TARGET liblzma) # the raw-LZMA yardstick
find_package(Threads REQUIRED)
add_executable(pack ${PACK_SRC_DIR}/pack.cpp ${PACK_SRC_DIR}/pe.cpp ${PACK_SRC_DIR}/map_file.cpp
    ${PACK_SRC_DIR}/output.cpp ${PACK_GEN_DIR}/pack_stage2.h ${PACK_GEN_DIR}/pack_stage1.h)
target_link_libraries(pack PRIVATE PkgConfig::PACK_LZMA Threads::Threads)
target_include_directories(pack PRIVATE ${PACK_SRC_DIR} ${PACK_GEN_DIR})
target_compile_features(pack PRIVATE cxx_std_17)
target_compile_options(pack PRIVATE -O2 -Wall)
set_target_properties(pack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(pack_unit_tests ${PACK_TEST_DIR}/test_model.cpp ${PACK_GEN_DIR}/pack_stage2.h)
target_include_directories(pack_unit_tests PRIVATE ${PACK_SRC_DIR} ${PACK_GEN_DIR})
target_compile_features(pack_unit_tests PRIVATE cxx_std_17)
target_compile_options(pack_unit_tests PRIVATE -O2)
target_link_libraries(pack_unit_tests PRIVATE GTest::gtest_main)
set_target_properties(pack_unit_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Win32 fixtures: no CRT, linked like the intro.
set(PACK_FIX_DIR ${CMAKE_BINARY_DIR}/pack_fixtures)
set(PACK_FIX_FLAGS -Os -std=c99 -ffreestanding -nostdlib -fno-asynchronous-unwind-tables
    -fno-tree-loop-distribute-patterns -fno-stack-protector
    -Wl,-e,_entry@0 -Wl,--disable-dynamicbase -Wl,--image-base,0x400000 -s)
find_program(PACK_MINGW_WINDRES i686-w64-mingw32-windres REQUIRED) # fixture_res's resources
set(PACK_FIXTURE_OUTPUTS)
# pack_fixture(NAME [DEFINES -D...] [RC file.rc]): ${PACK_FIX_DIR}/NAME.exe and NAME.map from
# fixtures/fixture.c.
function(pack_fixture fx)
    cmake_parse_arguments(PARSE_ARGV 1 _pf "" "RC" "DEFINES")
    set(_extra_src)
    set(_deps ${PACK_TEST_DIR}/fixtures/fixture.c)
    set(_rc_cmd)
    if(_pf_RC)
        set(_res ${PACK_FIX_DIR}/${fx}.res.o)
        set(_rc_cmd COMMAND ${PACK_MINGW_WINDRES} -O coff -o ${_res} ${PACK_TEST_DIR}/fixtures/${_pf_RC})
        set(_extra_src ${_res})
        list(APPEND _deps ${PACK_TEST_DIR}/fixtures/${_pf_RC})
    endif()
    add_custom_command(
        OUTPUT ${PACK_FIX_DIR}/${fx}.exe ${PACK_FIX_DIR}/${fx}.map
        COMMAND ${CMAKE_COMMAND} -E make_directory ${PACK_FIX_DIR}
        ${_rc_cmd}
        COMMAND ${PACK_MINGW_GCC} ${PACK_FIX_FLAGS} ${_pf_DEFINES}
                -o ${PACK_FIX_DIR}/${fx}.exe -Wl,-Map=${PACK_FIX_DIR}/${fx}.map
                ${PACK_TEST_DIR}/fixtures/fixture.c ${_extra_src} -lkernel32 -luser32
        DEPENDS ${_deps}
        COMMENT "pack: building test fixture ${fx}.exe"
        VERBATIM)
    set(PACK_FIXTURE_OUTPUTS ${PACK_FIXTURE_OUTPUTS} ${PACK_FIX_DIR}/${fx}.exe PARENT_SCOPE)
endfunction()
pack_fixture(fixture)
pack_fixture(fixture_big DEFINES -DBIG=1)
# a string table and an RCDATA resource, read back with LoadStringA / LoadResource
pack_fixture(fixture_res DEFINES -DRES=1 RC fixture.rc)
# prints the process's working set and commit at the original entry point
pack_fixture(fixture_mem DEFINES -DMEMCHECK=1)
# exports NvOptimusEnablement and AmdPowerXpressRequestHighPerformance (DWORD 1) and reads
# them back with GetProcAddress on itself
pack_fixture(fixture_exports DEFINES -DEXPORTS=1)
add_custom_target(pack_fixtures ALL DEPENDS ${PACK_FIXTURE_OUTPUTS})

# intro_pack(IN OUT MAP [DEPENDS target...]): OUT is the packed IN; report in
# OUT.report.txt, the same figures as JSON in OUT.pack.json; the target is
# <name of OUT>_packed (intro.exe -> intro_packed).
# DEPENDS: targets that produce IN/MAP when they come from another directory or
# an ExternalProject.  INTRO_PACK_ARGS adds options, e.g. --search 500 (a
# deterministic model search of 500 codings per part; none by default).
set(INTRO_PACK_ARGS "" CACHE STRING "extra arguments for pack in intro_pack()")
function(intro_pack IN OUT MAP)
    cmake_parse_arguments(PARSE_ARGV 3 _ip "" "" "DEPENDS")
    separate_arguments(_extra UNIX_COMMAND "${INTRO_PACK_ARGS}")
    add_custom_command(
        OUTPUT ${OUT} ${OUT}.report.txt ${OUT}.pack.json
        COMMAND $<TARGET_FILE:pack> ${IN} -o ${OUT} --map ${MAP} --report ${OUT}.report.txt
                --json ${OUT}.pack.json ${_extra}
        DEPENDS pack ${IN} ${MAP} ${_ip_DEPENDS}
        COMMENT "pack: ${IN} -> ${OUT}"
        VERBATIM)
    get_filename_component(_name ${OUT} NAME_WE)
    add_custom_target(${_name}_packed ALL DEPENDS ${OUT})
    if(_ip_DEPENDS)
        add_dependencies(${_name}_packed ${_ip_DEPENDS})
    endif()
endfunction()
