# The batch manifest: fields, quoting, every error located, clashes between lines, shards.
add_executable(batch_tests manifest_test.cpp)
target_link_libraries(batch_tests PRIVATE fapgen::synth fapgen_test_support GTest::gtest_main)
fapgen_target_defaults(batch_tests)
gtest_discover_tests(batch_tests TEST_PREFIX batch. DISCOVERY_TIMEOUT 60)

# The command: batch against synth run one utterance at a time, failures, manifest errors,
# determinism and the progress line (batch_test.py describes each case); the shards under GNU
# parallel and the examples of docs/batch.md when it is installed (.ci/setup installs it).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the batch command tests are left out")
  return()
endif()
set(batch_cases singles same-as-synth failures manifest-error deterministic progress)
find_program(FAPGEN_PARALLEL parallel)
if(FAPGEN_PARALLEL)
  list(APPEND batch_cases shards-parallel docs-examples)
else()
  message(STATUS "GNU parallel not found: the batch shards test is left out")
endif()
foreach(case ${batch_cases})
  add_test(NAME batch.cli.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.py
                   $<TARGET_FILE:fapgen> ${PROJECT_SOURCE_DIR}/examples
                   ${PROJECT_SOURCE_DIR}/tests/synth/data ${CMAKE_CURRENT_BINARY_DIR}/work/${case}
                   ${case} ${FAPGEN_PARALLEL})
  set_tests_properties(batch.cli.${case} PROPERTIES TIMEOUT 120)
endforeach()
# synth's outputs of the corpus, made once for the cases that compare with them.
set_tests_properties(batch.cli.singles PROPERTIES FIXTURES_SETUP batch-singles)
foreach(case same-as-synth shards-parallel docs-examples)
  if(TEST batch.cli.${case})
    set_tests_properties(batch.cli.${case} PROPERTIES FIXTURES_REQUIRED batch-singles)
  endif()
endforeach()
