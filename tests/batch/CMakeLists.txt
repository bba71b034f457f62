# The batch manifest: fields, quoting, every error located, clashes between lines, shards.
add_executable(batch_tests manifest_test.cpp)
target_link_libraries(batch_tests PRIVATE fapgen::synth fapgen_test_support GTest::gtest_main)
fapgen_target_defaults(batch_tests)
gtest_discover_tests(batch_tests TEST_PREFIX batch. DISCOVERY_TIMEOUT 60)
