add_executable(timing_tests
  formats_test.cpp
  errors_test.cpp
  grouping_test.cpp
  property_test.cpp)
target_link_libraries(timing_tests PRIVATE fapgen::synth fapgen_test_support GTest::gtest_main)
target_compile_definitions(timing_tests PRIVATE
  FAPGEN_TIMING_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FAPGEN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
fapgen_target_defaults(timing_tests)
gtest_discover_tests(timing_tests TEST_PREFIX timing. DISCOVERY_TIMEOUT 60)

# The command line: `fapgen synth` on each format (cli_test.cmake describes each case).
set(timing_cli_cases
    same-vp.lab same-vp.TextGrid same-vp-short.TextGrid same-vp.pho same-vp.segs
    same-vp.marytts same-vp.psdur same-vp.marks same-vp.azure.jsonl same-vp.list same-vp-phones.lab
    same-vp-phones.TextGrid list-without-pw forced-format tier-option detect-note
    error-htk-unit error-htk-overlap error-htk-order error-htk-truncated error-htk-mismatch
    error-phones-mismatch error-textgrid-unit error-textgrid-overlap error-textgrid-truncated
    error-pho-unit error-pho-truncated error-festival-order error-festival-truncated
    error-marytts-unit error-flite-order error-polly-unit error-polly-truncated
    error-azure-viseme error-azure-order
    error-list-unit error-list-truncated error-unknown-format error-visemes-only)
foreach(case ${timing_cli_cases})
  add_test(NAME timing.cli.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${case}
                   -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work/${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
endforeach()
