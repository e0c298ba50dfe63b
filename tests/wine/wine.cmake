# The exe under 32-bit Wine on Xvfb. A fixture starts Xvfb and makes one Wine prefix per run;
# the Wine tests hold a resource lock (one at a time).
add_test(NAME wine_setup COMMAND ${HOST_PYTHON} ${T}/wine/wine_fixture.py setup ${CMAKE_BINARY_DIR})
add_test(NAME wine_cleanup COMMAND ${HOST_PYTHON} ${T}/wine/wine_fixture.py cleanup ${CMAKE_BINARY_DIR})
set_tests_properties(wine_setup PROPERTIES FIXTURES_SETUP wine)
set_tests_properties(wine_cleanup PROPERTIES FIXTURES_CLEANUP wine)
add_test(NAME wine_end_to_end COMMAND ${HOST_PYTHON} ${T}/wine/wine_e2e.py ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/intro.exe ${CMAKE_BINARY_DIR}/intro-test.exe ${CMAKE_BINARY_DIR}/intro-fallback.exe)
# Every beat `intro-headless info` lists at 640x360, and two 1080p instants (t=10 differed by
# max 101 at 1080p; the legs orbit, from 50 s, is where the survey's worst frames are).
add_test(NAME wine_pixels COMMAND ${HOST_PYTHON} ${T}/wine/wine_pixels.py ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/intro-test.exe --size 640x360 --extra 10@1920x1080 --extra 57.5@1920x1080)
add_test(NAME wine_packed_captures_identical COMMAND ${HOST_PYTHON} ${T}/wine/wine_pixels.py --identical
    ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/intro-test.exe ${CMAKE_BINARY_DIR}/intro-test-unpacked.exe
    14.000 640x360 76.000 640x360)
set(WINE_TESTS wine_end_to_end wine_pixels wine_packed_captures_identical)
# Limits for "hung" on an idle 2-core machine (each at least 4x the test's idle cost: the end to
# end test 195 s, the packed captures 60 s), scaled by the load when ctest runs
# (tests/timeouts.cmake). wine_pixels captures all its instants in one exe start.
set_tests_properties(${WINE_TESTS} PROPERTIES FIXTURES_REQUIRED wine RESOURCE_LOCK wine TIMEOUT 900)
