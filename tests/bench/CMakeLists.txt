# Benchmarks print figures and are run by hand, never as tests (docs/performance.md): the
# whole-program figures with their baselines from tests/bench/benchmarks.sh, the kernels from
# fapgen_bench (Google Benchmark, Debian's libbenchmark-dev), built with everything so that it
# keeps compiling.

# The fast paths of the render loop agree with the plain computations they replace.
add_executable(bench_fast_paths_tests fast_paths_test.cpp)
target_link_libraries(bench_fast_paths_tests PRIVATE fapgen::synth fmt::fmt GTest::gtest_main)
fapgen_target_defaults(bench_fast_paths_tests)
gtest_discover_tests(bench_fast_paths_tests TEST_PREFIX bench. DISCOVERY_TIMEOUT 60)

# The kernels (Google Benchmark): build/tests/bench/fapgen_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(fapgen_bench fapgen_bench.cpp)
  target_link_libraries(fapgen_bench PRIVATE fapgen::synth benchmark::benchmark)
  target_compile_definitions(fapgen_bench
                             PRIVATE FAPGEN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  fapgen_target_defaults(fapgen_bench)
endif()
