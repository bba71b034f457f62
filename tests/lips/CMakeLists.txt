add_executable(lips_tests
  coarticulation_test.cpp)
target_link_libraries(lips_tests PRIVATE fapgen::synth GTest::gtest_main)
fapgen_target_defaults(lips_tests)
gtest_discover_tests(lips_tests TEST_PREFIX lips. DISCOVERY_TIMEOUT 60)
