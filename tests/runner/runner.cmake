# The runner's command line: options, exit codes, messages.
add_test(NAME runner_cli COMMAND ${HOST_PYTHON} ${T}/runner/cli_test.py ${RUNNER})
# The NaN / Inf / absurd-value marker over the whole timeline, every 0.5 s at 320x180 (issue 13;
# issue 15 item 8): none may be found.
add_test(NAME runner_value_check COMMAND ${RUNNER} check --size 320x180 --fps 2)
