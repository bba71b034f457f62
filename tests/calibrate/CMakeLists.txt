# fapgen calibrate: the track readers and writer, the estimators' arithmetic (track_test.cpp),
# and the command from outside (calibrate_test.py): the formats, every located error, and round
# trips through synth --model over a generated utterance (a second or two each).
add_executable(calibrate_tests track_test.cpp)
target_link_libraries(calibrate_tests PRIVATE fapgen::synth GTest::gtest_main)
target_compile_definitions(calibrate_tests PRIVATE
                           FAPGEN_CALIBRATE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
fapgen_target_defaults(calibrate_tests)
gtest_discover_tests(calibrate_tests TEST_PREFIX calibrate. DISCOVERY_TIMEOUT 60)

find_package(Python3 3.11 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 (3.11 or later, for tomllib) not found: the calibrate CLI tests are "
                 "left out")
  return()
endif()
foreach(case formats errors no-video roundtrip-exact roundtrip-range determinism)
  add_test(NAME calibrate.cli.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_test.py ${case}
                   $<TARGET_FILE:fapgen> ${CMAKE_CURRENT_SOURCE_DIR}/data
                   ${CMAKE_CURRENT_BINARY_DIR}/cli-work/${case})
endforeach()
