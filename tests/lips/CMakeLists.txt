add_executable(lips_tests
  coarticulation_test.cpp
  phone_sets_test.cpp)
target_link_libraries(lips_tests PRIVATE fapgen::synth GTest::gtest_main)
target_compile_definitions(lips_tests PRIVATE FAPGEN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                                              FAPGEN_DOCS="${PROJECT_SOURCE_DIR}/docs")
fapgen_target_defaults(lips_tests)
gtest_discover_tests(lips_tests TEST_PREFIX lips. DISCOVERY_TIMEOUT 60)

# The lips on the streams the fapgen program writes (and fapgen-speak's timing, when it is
# built), read back with the FAP reader.
add_executable(lips_stream_tests streams_test.cpp)
target_link_libraries(lips_stream_tests PRIVATE fapgen::fap GTest::gtest_main)
target_compile_definitions(lips_stream_tests PRIVATE
  FAPGEN_BIN="$<TARGET_FILE:fapgen>"
  FAPGEN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FAPGEN_TIMING_DATA="${PROJECT_SOURCE_DIR}/tests/timing/data"
  FAPGEN_LIPS_WORK="${CMAKE_CURRENT_BINARY_DIR}/streams")
add_dependencies(lips_stream_tests fapgen)
if(TARGET fapgen-speak)
  target_compile_definitions(lips_stream_tests PRIVATE
    FAPGEN_SPEAK_BIN="$<TARGET_FILE:fapgen-speak>")
  add_dependencies(lips_stream_tests fapgen-speak)
endif()
fapgen_target_defaults(lips_stream_tests)
gtest_discover_tests(lips_stream_tests TEST_PREFIX lips. DISCOVERY_TIMEOUT 60)
