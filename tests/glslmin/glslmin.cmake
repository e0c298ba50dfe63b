# glslmin tests; include()d from the top-level CMakeLists.txt.
if(NOT PYTHON3)
    find_program(PYTHON3 python3 REQUIRED)
endif()
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# stage tests, golden outputs, corpus compiled with glslangValidator
add_test(NAME glslmin_unit
         COMMAND ${PYTHON3} -m unittest discover
                 -s ${CMAKE_SOURCE_DIR}/tests/glslmin -p "test_*.py"
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(glslmin_unit PROPERTIES
    ENVIRONMENT "GLSLANG_VALIDATOR=${GLSLANG_VALIDATOR}")

# every project shader minifies and the output compiles
add_test(NAME glslmin_project_shaders
         COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/tests/glslmin/check_shaders.py
                 ${CMAKE_SOURCE_DIR}/shaders ${GLSLANG_VALIDATOR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
