# Unit, corpus and property tests of the FAP format layer (fapgen::fap) and its JSON writer.
add_executable(fap_tests
  compare_test.cpp
  corpus_test.cpp
  json_test.cpp
  output_test.cpp
  property_test.cpp
  reader_test.cpp
  statistics_test.cpp
  streaming_test.cpp
  support.cpp
  table_test.cpp
  utf8_test.cpp
  writer_test.cpp)
target_link_libraries(fap_tests PRIVATE fapgen::fap fapgen_test_support GTest::gtest_main)
target_compile_definitions(fap_tests PRIVATE FAPGEN_CORPUS_DIR="${FAPGEN_CORPUS_DIR}")
fapgen_target_defaults(fap_tests)
gtest_discover_tests(fap_tests TEST_PREFIX "fap." DISCOVERY_TIMEOUT 30)
