# build/intro-edit on Xvfb (tests/edit/edit_test.py): each test starts its own Xvfb; they run one
# at a time.
foreach(what keys shader song story cli)
    add_test(NAME edit_${what} COMMAND ${HOST_PYTHON} ${T}/edit/edit_test.py ${what} ${CMAKE_BINARY_DIR})
    set_tests_properties(edit_${what} PROPERTIES RESOURCE_LOCK edit TIMEOUT 120)
endforeach()
# The shader reload is timed (within 1 s of the save): alone, not beside the golden renders.
set_tests_properties(edit_shader PROPERTIES RUN_SERIAL TRUE)
