# Issue 16: the toolchain's fuzz suite (tests/fuzz/fuzz.py): seeded, reproducible bad input for
# the packer, the minifier, the runner and tools/package; each case must end in valid output or
# a documented one-line refusal. The default case counts keep the four under two minutes
# together on the project's 2-core machine (README, "Fuzz suite"); run longer by hand with
# `tests/fuzz/fuzz.py TARGET --build build --cases N`.
foreach(target pack glslmin runner package)
    add_test(NAME fuzz_${target} COMMAND ${HOST_PYTHON} ${T}/fuzz/fuzz.py ${target}
        --build ${CMAKE_BINARY_DIR})
    # (fuzz_runner costs 108 s idle: 600 s is over 5x it; scaled by the load, tests/timeouts.cmake)
    set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 600)
endforeach()
# The harness goes red: stand-in tools that crash, hang, print a traceback, leave a partial file,
# replace a symlink or change their input must each be caught (and well-behaved ones pass).
add_test(NAME fuzz_harness_goes_red COMMAND ${HOST_PYTHON} ${T}/fuzz/fuzz.py selftest
    --build ${CMAKE_BINARY_DIR})
# Issue 16: tools/storyc and tools/songc write their outputs whole and in place (symlink, FIFO,
# device, a full disk, a folder).
add_test(NAME fuzz_build_tool_outputs COMMAND ${HOST_PYTHON} ${T}/fuzz/build_tools_outputs.py
    ${CMAKE_SOURCE_DIR})
