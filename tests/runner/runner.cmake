# The runner's command line: options, exit codes, messages.
add_test(NAME runner_cli COMMAND ${HOST_PYTHON} ${T}/runner/cli_test.py ${RUNNER})
# Issue 16: outputs written atomically in place (FIFO, symlink, /dev/full, umask, a failed write,
# out of memory, SIGINT during precalc).
add_test(NAME runner_outputs COMMAND ${HOST_PYTHON} ${T}/runner/output_test.py ${RUNNER})
set_tests_properties(runner_outputs PROPERTIES TIMEOUT 300)
# The NaN / Inf / absurd-value marker over the whole timeline, every 0.5 s at 320x180 (issue 13;
# issue 15 item 8): none may be found.
add_test(NAME runner_value_check COMMAND ${RUNNER} check --size 320x180 --fps 2)
