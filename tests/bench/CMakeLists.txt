# Benchmarks print figures and are run by hand, never as tests:
#   cmake --build build --target fap_io_bench && build/tests/bench/fap_io_bench
add_executable(fap_io_bench EXCLUDE_FROM_ALL fap_io_bench.cpp)
target_link_libraries(fap_io_bench PRIVATE fapgen::fap)
fapgen_target_defaults(fap_io_bench)

# The fast paths of the render loop agree with the plain computations they replace.
add_executable(bench_fast_paths_tests fast_paths_test.cpp)
target_link_libraries(bench_fast_paths_tests PRIVATE fapgen::synth fmt::fmt GTest::gtest_main)
fapgen_target_defaults(bench_fast_paths_tests)
gtest_discover_tests(bench_fast_paths_tests TEST_PREFIX bench. DISCOVERY_TIMEOUT 60)

# The stages of synthesis on the example repeated for an hour (Google Benchmark, when found):
#   cmake --build build --target synth_bench && build/tests/bench/synth_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(synth_bench EXCLUDE_FROM_ALL synth_bench.cpp)
  target_link_libraries(synth_bench PRIVATE fapgen::synth benchmark::benchmark)
  target_compile_definitions(synth_bench
                             PRIVATE FAPGEN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  fapgen_target_defaults(synth_bench)
endif()
