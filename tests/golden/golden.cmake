# Golden frames (manifest.txt), both back ends, against the committed images and hash record.
foreach(backend egl osmesa)
    add_test(NAME golden_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --runner ${RUNNER} --backend ${backend} --out ${CMAKE_BINARY_DIR}/golden-${backend})
endforeach()
# The minifier changes no frame: the runner built with the compo exe's minified shaders renders
# pixels identical to the hash record of the readable build (or, on a renderer the record does
# not know, to the readable build's frames rendered here).
foreach(backend egl osmesa)
    add_test(NAME golden_minified_shaders_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --exact-as ${RUNNER} --runner ${CMAKE_BINARY_DIR}/intro-headless-minified --backend ${backend}
        --out ${CMAKE_BINARY_DIR}/golden-minified-${backend})
endforeach()
# The back ends agree: on the frames golden_egl and golden_osmesa rendered (a fixture: they run
# first, and rendering them twice would cost the suite two more precalcs per scene).
add_test(NAME golden_backends_agree COMMAND ${HOST_PYTHON} ${T}/golden/golden.py backends
    --frames ${CMAKE_BINARY_DIR}/golden-egl ${CMAKE_BINARY_DIR}/golden-osmesa)
set_tests_properties(golden_egl golden_osmesa PROPERTIES FIXTURES_SETUP golden_frames)
set_tests_properties(golden_backends_agree PROPERTIES FIXTURES_REQUIRED golden_frames)
add_test(NAME golden_harness_goes_red COMMAND ${HOST_PYTHON} ${T}/golden/golden.py selftest)
# The native binaries take their float maths from src/platform/native/portable_math.cpp, none
# from glibc's CPU-dependent versions (issue 23).
add_test(NAME golden_portable_maths COMMAND ${HOST_PYTHON} ${T}/golden/portable_maths.py
    ${RUNNER} ${CMAKE_BINARY_DIR}/intro-headless-minified ${CMAKE_BINARY_DIR}/intro-edit
    --tests ${CMAKE_BINARY_DIR}/tests/unit-tests ${CMAKE_BINARY_DIR}/tests/audio-tests)
# The goldens under emulated CPUs (glibc without FMA/AVX2, llvmpipe with the CPU's own FMA/AVX2
# at 256 bits, SSE4.1 at 256 bits, and one frame under qemu-user as a Nehalem, which has no AVX):
# each within the tolerance, and the hash record kept wherever llvmpipe is held to SSE4.1.
add_test(NAME golden_cpu_variants COMMAND ${HOST_PYTHON} ${T}/golden/golden.py variants
    --runner ${RUNNER} --out ${CMAKE_BINARY_DIR}/golden-variants --qemu-cpu Nehalem)
# (limits for "hung" on an idle 2-core machine, 4x and more its idle cost; scaled by the load)
set_tests_properties(golden_egl golden_osmesa golden_minified_shaders_egl golden_minified_shaders_osmesa
    golden_backends_agree PROPERTIES TIMEOUT 600)
set_tests_properties(golden_cpu_variants PROPERTIES TIMEOUT 1800)
