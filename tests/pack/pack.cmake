# The packer's tests (tools/pack). Meant to be included from tests/tests.cmake's list of
# fragments; until that line exists tools/pack/pack.cmake includes it (include_guard: once).
#   pack_unit   GoogleTest: model round trips, x86 filter symmetry, stage-1 model
#   pack_cli    the pack command line: --model-only round trips, refusals, and the packed
#               fixtures as files (pefile without warnings, report, JSON sidecar)
#   pack_wine   packed fixtures run under 32-bit Wine (the CTest Wine fixture's prefix and
#               display) and compared with the unpacked ones
include_guard(GLOBAL)
set(PACK_TEST_DIR ${CMAKE_SOURCE_DIR}/tests/pack)
set(PACK_TEST_ENV "PACK_BIN=${CMAKE_BINARY_DIR}/pack;PACK_FIXTURES=${CMAKE_BINARY_DIR}/pack_fixtures"
    "PACK_BUILD_DIR=${CMAKE_BINARY_DIR}")
add_test(NAME pack_unit COMMAND pack_unit_tests)
add_test(NAME pack_cli COMMAND ${HOST_PYTHON} -m unittest -v test_pack.ModelOnly test_pack.BadInputs
    test_pack.Hardening test_pack.Determinism test_pack.PackedOutput WORKING_DIRECTORY ${PACK_TEST_DIR})
add_test(NAME pack_wine COMMAND ${HOST_PYTHON} -m unittest -v test_pack.WineFixtures
    test_pack.WineHardening test_pack.StubCorpus WORKING_DIRECTORY ${PACK_TEST_DIR})
set_tests_properties(pack_cli pack_wine PROPERTIES ENVIRONMENT "${PACK_TEST_ENV}" TIMEOUT 900)
set_tests_properties(pack_wine PROPERTIES FIXTURES_REQUIRED wine RESOURCE_LOCK wine)
