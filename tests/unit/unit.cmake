# Unit tests (GoogleTest): the core's maths, generators, animation, lighting integrals and the
# C++/GLSL layout, and the runtime replacements against libm. Tests that need GL create a
# headless context through the runner's back end (gl_context.h).
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
add_executable(unit-tests ${UNIT_TEST_SOURCES} ${RUNTIME_SOURCES}
    ${CMAKE_SOURCE_DIR}/src/platform/headless/backend.cpp
    ${CMAKE_SOURCE_DIR}/src/platform/headless/gl_debug.cpp)
target_link_libraries(unit-tests PRIVATE intro_core GTest::gtest_main PkgConfig::EGL PkgConfig::OSMESA)
set_target_properties(unit-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(unit-tests TEST_PREFIX unit_ DISCOVERY_TIMEOUT 60)
