add_executable(lips_tests
  coarticulation_test.cpp
  phone_sets_test.cpp)
target_link_libraries(lips_tests PRIVATE fapgen::synth GTest::gtest_main)
target_compile_definitions(lips_tests PRIVATE FAPGEN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                                              FAPGEN_DOCS="${PROJECT_SOURCE_DIR}/docs")
fapgen_target_defaults(lips_tests)
gtest_discover_tests(lips_tests TEST_PREFIX lips. DISCOVERY_TIMEOUT 60)
