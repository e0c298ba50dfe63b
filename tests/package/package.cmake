# Issue 8: `intro-headless video` and tools/package (included from tests/tests.cmake).
# Each test works in its own folder under build/tests/package/.
set(PACKAGE_TEST ${CMAKE_SOURCE_DIR}/tests/package/test_package.py)
set(PACKAGE_WORK ${CMAKE_BINARY_DIR}/tests/package)
foreach(case capture bad_args no_ffmpeg interrupt package package_video safety)
    add_test(NAME package_${case} COMMAND /usr/bin/python3 ${PACKAGE_TEST} ${case}
        --runner ${CMAKE_BINARY_DIR}/intro-headless --source ${CMAKE_SOURCE_DIR} --work ${PACKAGE_WORK})
    set_tests_properties(package_${case} PROPERTIES TIMEOUT 600)
endforeach()
# The 1080p captures and the screenshot are the heavy ones: not two at once on a small machine.
set_tests_properties(package_capture package_interrupt package_package package_package_video
    PROPERTIES RESOURCE_LOCK package_render)
