# The runner's command line: options, exit codes, messages.
add_test(NAME runner_cli COMMAND ${HOST_PYTHON} ${T}/runner/cli_test.py ${RUNNER})
