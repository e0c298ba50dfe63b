# The music (src/audio, tools/songc): the DSP parts against their definitions, the song and
# its sync with the story (GoogleTest), the song compiler, the runner's `audio` command and
# the video's sound, the soundtrack's golden record and loudness, the exe's own render under
# Wine, and the size budget.
file(GLOB AUDIO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
add_executable(audio-tests ${AUDIO_TEST_SOURCES})
target_link_libraries(audio-tests PRIVATE intro_core GTest::gtest_main)
target_compile_options(audio-tests PRIVATE ${WARNINGS})
set_target_properties(audio-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(audio-tests TEST_PREFIX audio_ DISCOVERY_TIMEOUT 60)

set(A ${T}/audio)
add_test(NAME audio_songc COMMAND ${HOST_PYTHON} ${A}/test_songc.py)
add_test(NAME audio_cli COMMAND ${HOST_PYTHON} ${A}/test_cli.py ${RUNNER})
add_test(NAME audio_golden COMMAND ${HOST_PYTHON} ${A}/golden.py check --runner ${RUNNER}
    --out ${CMAKE_BINARY_DIR}/audio-golden)
add_test(NAME audio_golden_goes_red COMMAND ${HOST_PYTHON} ${A}/golden.py selftest)
add_test(NAME audio_loudness COMMAND ${HOST_PYTHON} ${A}/loudness.py --runner ${RUNNER}
    --out ${CMAKE_BINARY_DIR}/audio-loudness)
add_test(NAME audio_video_has_sound COMMAND ${HOST_PYTHON} ${A}/test_video.py ${RUNNER}
    ${CMAKE_BINARY_DIR}/audio-video)
add_test(NAME audio_size_budget COMMAND ${HOST_PYTHON} ${A}/size_budget.py ${CMAKE_BINARY_DIR})
# intro-test.exe /wav under Wine against the native render (the Wine fixture: tests/wine).
add_test(NAME audio_wine_wav COMMAND ${HOST_PYTHON} ${A}/wine_wav.py ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/intro-test.exe ${RUNNER})
set_tests_properties(audio_wine_wav PROPERTIES FIXTURES_REQUIRED wine RESOURCE_LOCK wine TIMEOUT 600)
