# Issue 14, the direction (included from tests/tests.cmake). The camera's clearance, angular
# bounds and the beats are unit tests (tests/unit/test_direction.cpp); here: the story compiler.
add_test(NAME direction_story_compiler COMMAND ${HOST_PYTHON} ${T}/direction/test_storyc.py)
