# Test registration beyond the unit tests (included from CMakeLists.txt, native build only).
set(RUNNER ${CMAKE_BINARY_DIR}/intro-headless)
