add_executable(synth_tests
  annotation_test.cpp
  audacity_test.cpp
  blend_bias_test.cpp
  face_test.cpp
  lip_analysis_test.cpp
  model_test.cpp
  pipeline_test.cpp
  settings_test.cpp
  statistics_test.cpp
  streaming_test.cpp
  view_test.cpp)
target_link_libraries(synth_tests PRIVATE fapgen::synth fapgen_test_support GTest::gtest_main)
fapgen_target_defaults(synth_tests)
gtest_discover_tests(synth_tests TEST_PREFIX synth. DISCOVERY_TIMEOUT 60)

# The command line: run the built fapgen on small inputs (cli_test.cmake describes each case).
set(cli_cases example-validates determinism head-none head-random model-roundtrip stdin-timing
              nominal-timing analyze-example analyze-lips model-errors
              error-pa-range error-pa-negative error-missing-syllables error-unknown-tone
              error-missing-tone error-count-short error-count-long error-label-mismatch
              error-overlap error-backward error-model-value error-model-gain
              error-timing-far)
foreach(case ${cli_cases})
  add_test(NAME synth.cli.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${case}
                   -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DEXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/../../examples
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work/${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
endforeach()
