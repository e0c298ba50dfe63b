# The exe's make-up: imports, no CRT, no TLS, no constructors (unpacked), and the packed exes
# (pefile without warnings, build/intro.exe within 65,536 bytes).
add_test(NAME exe_pe_checks COMMAND ${HOST_PYTHON} ${T}/exe/pe_checks.py
    ${CMAKE_BINARY_DIR}/intro-unpacked.exe ${CMAKE_BINARY_DIR}/intro-test-unpacked.exe)
add_test(NAME exe_packed_checks COMMAND ${HOST_PYTHON} ${T}/exe/packed_checks.py
    ${CMAKE_BINARY_DIR}/intro.exe ${CMAKE_BINARY_DIR}/intro-test.exe)
# The compo package's fallback: an ordinary exe (relocations, ASLR, DEP, a DPI-aware manifest).
add_test(NAME exe_fallback_checks COMMAND ${HOST_PYTHON} ${T}/exe/fallback_checks.py
    ${CMAKE_BINARY_DIR}/intro-fallback.exe)
