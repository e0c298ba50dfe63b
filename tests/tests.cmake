# Every test area registers its tests in a .cmake file beside them (included from
# CMakeLists.txt, native build only). Names follow one pattern: <area>_<what>, lowercase (the
# unit tests: unit_<Suite>.<Case>). Python test scripts use Debian's python3 (numpy, PIL and
# pefile come from Debian packages).
set(RUNNER ${CMAKE_BINARY_DIR}/intro-headless)
set(T ${CMAKE_SOURCE_DIR}/tests)

foreach(area unit shaders exe runner golden wine glslmin pack package pbr direction audio edit fuzz)
    include(${T}/${area}/${area}.cmake)
endforeach()

# Every TIMEOUT above is scaled by the machine's slowdown when ctest runs (tests/timeouts.cmake).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${T}/timeouts.cmake)
