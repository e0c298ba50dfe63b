# Run by ctest itself, before the tests' own lines (tests/tests.cmake adds it to the directory's
# TEST_INCLUDE_FILES): every TIMEOUT a test states is the limit on an idle 2-core machine (at
# least 4 times the test's idle cost, issue 23) and is multiplied here by how much slower the
# machine runs now, so that a busy machine makes a test slow, never red. The factor, as in
# tools/lib/test_time.py: INTRO_TEST_TIME_SCALE when tools/test measured it at the start of
# the run, at least the 1-minute load average per CPU now, and at least 1.
set(_intro_scale 100) # percent
if(DEFINED ENV{INTRO_TEST_TIME_SCALE} AND "$ENV{INTRO_TEST_TIME_SCALE}" MATCHES "^([0-9]+)(\\.([0-9]))?")
    set(_intro_tenths "${CMAKE_MATCH_3}")
    if(_intro_tenths STREQUAL "")
        set(_intro_tenths 0)
    endif()
    math(EXPR _intro_scale "${CMAKE_MATCH_1} * 100 + ${_intro_tenths} * 10")
endif()
if(EXISTS /proc/loadavg)
    file(READ /proc/loadavg _intro_load)
    cmake_host_system_information(RESULT _intro_cpus QUERY NUMBER_OF_LOGICAL_CORES)
    if(_intro_load MATCHES "^([0-9]+)\\.([0-9][0-9])" AND _intro_cpus GREATER 0)
        math(EXPR _intro_by_load "(${CMAKE_MATCH_1} * 100 + ${CMAKE_MATCH_2}) / ${_intro_cpus}")
        if(_intro_by_load GREATER _intro_scale)
            set(_intro_scale ${_intro_by_load})
        endif()
    endif()
endif()
if(_intro_scale LESS 100)
    set(_intro_scale 100)
endif()

# set_tests_properties, with each TIMEOUT value scaled; the other values passed on untouched
# (bracket-quoted: an ENVIRONMENT list keeps its semicolons).
function(set_tests_properties)
    math(EXPR last "${ARGC} - 1")
    set(code "_set_tests_properties(")
    set(next_is_timeout FALSE)
    foreach(i RANGE ${last})
        set(arg "${ARGV${i}}")
        if(next_is_timeout)
            math(EXPR arg "(${arg} * ${_intro_scale} + 99) / 100")
            set(next_is_timeout FALSE)
        elseif(arg STREQUAL "TIMEOUT")
            set(next_is_timeout TRUE)
        endif()
        string(APPEND code " [==[${arg}]==]")
    endforeach()
    string(APPEND code ")")
    cmake_language(EVAL CODE "${code}")
endfunction()
