# Every shader of shaders/ compiles offline with glslangValidator.
add_test(NAME shaders_compile COMMAND ${HOST_PYTHON} ${T}/shaders/compile_all.py ${CMAKE_SOURCE_DIR}/shaders)
