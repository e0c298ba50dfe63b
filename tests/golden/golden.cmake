# Golden frames (manifest.txt), both back ends, against the committed images and hash record.
foreach(backend egl osmesa)
    add_test(NAME golden_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --runner ${RUNNER} --backend ${backend} --out ${CMAKE_BINARY_DIR}/golden-${backend})
endforeach()
# The minifier changes no frame: the runner built with the compo exe's minified shaders renders
# pixels identical to the hash record of the readable build.
foreach(backend egl osmesa)
    add_test(NAME golden_minified_shaders_${backend} COMMAND ${HOST_PYTHON} ${T}/golden/golden.py check
        --exact --runner ${CMAKE_BINARY_DIR}/intro-headless-minified --backend ${backend}
        --out ${CMAKE_BINARY_DIR}/golden-minified-${backend})
endforeach()
add_test(NAME golden_backends_agree COMMAND ${HOST_PYTHON} ${T}/golden/golden.py backends
    --runner ${RUNNER} --out ${CMAKE_BINARY_DIR}/golden-backends)
add_test(NAME golden_harness_goes_red COMMAND ${HOST_PYTHON} ${T}/golden/golden.py selftest)
