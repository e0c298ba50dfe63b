# Issue 14, the direction (included from tests/tests.cmake). The camera's clearance, angular
# bounds and the beats are unit tests (tests/unit/test_direction.cpp); here: the story compiler
# and the frozen-frame check, which renders the whole timeline.
add_test(NAME direction_story_compiler COMMAND ${HOST_PYTHON} ${T}/direction/test_storyc.py)
# 801 frames at 160x90 (10 fps): about 30 s on a loaded 2-core machine.
add_test(NAME direction_frozen_frames COMMAND ${HOST_PYTHON} ${T}/direction/frozen_frames.py
    --runner ${RUNNER} --out ${CMAKE_BINARY_DIR}/tests/direction/frozen)
# The harness goes red: the robot test scene's fixed cameras hold each view for 0.9 s.
add_test(NAME direction_frozen_frames_goes_red COMMAND ${HOST_PYTHON} ${T}/direction/frozen_frames.py
    --runner ${RUNNER} --out ${CMAKE_BINARY_DIR}/tests/direction/frozen-red --scene robot --to 2.9
    --max-static 0.5 --expect-frozen)
set_tests_properties(direction_frozen_frames PROPERTIES TIMEOUT 600)
