# PBR / IBL: the runner's `dump` command (layouts, names, exit codes).
add_test(NAME pbr_dump COMMAND ${HOST_PYTHON} ${T}/pbr/dump_test.py ${RUNNER}
    ${CMAKE_BINARY_DIR}/pbr-dump ${CMAKE_SOURCE_DIR}/src/config.h)
set_tests_properties(pbr_dump PROPERTIES TIMEOUT 300)
