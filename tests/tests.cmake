# Test registration beyond the unit tests (included from CMakeLists.txt, native build only).
# Python test scripts use Debian's python3 (numpy, PIL and pefile come from Debian packages).
set(RUNNER ${CMAKE_BINARY_DIR}/intro-headless)
set(T ${CMAKE_SOURCE_DIR}/tests)

# ---- shaders and the exe's make-up ------------------------------------------------------------
add_test(NAME shaders_compile COMMAND ${HOST_PYTHON} ${T}/shaders/compile_all.py ${CMAKE_SOURCE_DIR}/shaders)
add_test(NAME exe_pe_checks COMMAND ${HOST_PYTHON} ${T}/exe/pe_checks.py
    ${CMAKE_BINARY_DIR}/intro-unpacked.exe ${CMAKE_BINARY_DIR}/intro-test-unpacked.exe)
# The packed exes: pefile without warnings, and build/intro.exe within 65,536 bytes.
add_test(NAME exe_packed_checks COMMAND ${HOST_PYTHON} ${T}/exe/packed_checks.py
    ${CMAKE_BINARY_DIR}/intro.exe ${CMAKE_BINARY_DIR}/intro-test.exe)

# ---- the runner's command line --------------------------------------------------------------------
add_test(NAME runner_cli COMMAND ${HOST_PYTHON} ${T}/runner/cli_test.py ${RUNNER})

# ---- golden frames, both back ends ------------------------------------------------------------------
foreach(backend egl osmesa)
    add_test(NAME golden_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --runner ${RUNNER} --backend ${backend} --out ${CMAKE_BINARY_DIR}/golden-${backend})
endforeach()
# The minifier changes no frame: the runner built with the ship exe's minified shaders renders
# pixels identical to the hash record of the readable build.
foreach(backend egl osmesa)
    add_test(NAME golden_minified_shaders_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --exact --runner ${CMAKE_BINARY_DIR}/intro-headless-minified --backend ${backend}
        --out ${CMAKE_BINARY_DIR}/golden-minified-${backend})
endforeach()
add_test(NAME golden_backends_agree COMMAND ${HOST_PYTHON} ${T}/golden/golden.py backends
    --runner ${RUNNER} --out ${CMAKE_BINARY_DIR}/golden-backends)
add_test(NAME golden_harness_goes_red COMMAND ${HOST_PYTHON} ${T}/golden/golden.py selftest)

# ---- the exe under 32-bit Wine on Xvfb ------------------------------------------------------------
add_test(NAME wine_setup COMMAND ${HOST_PYTHON} ${T}/wine/wine_fixture.py setup ${CMAKE_BINARY_DIR})
add_test(NAME wine_cleanup COMMAND ${HOST_PYTHON} ${T}/wine/wine_fixture.py cleanup ${CMAKE_BINARY_DIR})
set_tests_properties(wine_setup PROPERTIES FIXTURES_SETUP wine)
set_tests_properties(wine_cleanup PROPERTIES FIXTURES_CLEANUP wine)
add_test(NAME wine_end_to_end COMMAND ${HOST_PYTHON} ${T}/wine/wine_e2e.py ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/intro.exe)
add_test(NAME wine_pixels COMMAND ${HOST_PYTHON} ${T}/wine/wine_pixels.py ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/intro-test.exe 14.000 640x360 46.000 640x360)
add_test(NAME wine_packed_captures_identical COMMAND ${HOST_PYTHON} ${T}/wine/wine_pixels.py --identical
    ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/intro-test.exe ${CMAKE_BINARY_DIR}/intro-test-unpacked.exe
    14.000 640x360 46.000 640x360)
set(WINE_TESTS wine_end_to_end wine_pixels wine_packed_captures_identical)
set_tests_properties(${WINE_TESTS} PROPERTIES FIXTURES_REQUIRED wine RESOURCE_LOCK wine TIMEOUT 600)

# ---- fragments of the other tools' tests ----------------------------------------------------------
foreach(fragment glslmin/glslmin.cmake package/package.cmake pbr/pbr.cmake)
    if(EXISTS ${T}/${fragment})
        include(${T}/${fragment})
    endif()
endforeach()
