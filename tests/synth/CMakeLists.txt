add_executable(synth_tests
  annotation_test.cpp
  audacity_test.cpp
  blend_bias_test.cpp
  face_test.cpp
  lip_analysis_test.cpp
  living_test.cpp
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
              live-output-is-input nominal-timing analyze-example analyze-lips model-errors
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

# synth as a stream, from outside: frames out of a pipe fed one PW at a time before its end,
# and peak memory for 1 h and 10 h of input within 10 % of each other and under 32 MB (GNU time
# measures it; the figure means nothing under the sanitizers).
find_package(Python3 COMPONENTS Interpreter)
find_program(FAPGEN_GNU_TIME time PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the streaming tests of synth are left out")
else()
  set(example ${PROJECT_SOURCE_DIR}/examples/victoria-peak)
  add_test(NAME synth.stream.live-pipe
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/streaming_cli_test.py live
                   $<TARGET_FILE:fapgen> ${example}.pw ${example}.txt)
  add_test(NAME synth.stream.live-pipe-htk
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/streaming_cli_test.py live
                   $<TARGET_FILE:fapgen> ${example}.pw ${example}.txt htk)
  add_test(NAME synth.stream.late-error
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/streaming_cli_test.py
                   late-error $<TARGET_FILE:fapgen> ${example}.pw ${example}.txt)
  if(FAPGEN_GNU_TIME)
    add_test(NAME synth.stream.memory
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/streaming_cli_test.py
                     memory ${FAPGEN_GNU_TIME} $<TARGET_FILE:fapgen> ${example}.pw ${example}.txt
                     60 600)
    set_tests_properties(synth.stream.memory PROPERTIES LABELS no-sanitizer)
  else()
    message(STATUS "/usr/bin/time (Debian package time) not found: synth.stream.memory is left out")
  endif()
endif()
