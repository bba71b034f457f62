# Benchmarks print figures and are run by hand, never as tests:
#   cmake --build build --target fap_io_bench && build/tests/bench/fap_io_bench
add_executable(fap_io_bench EXCLUDE_FROM_ALL fap_io_bench.cpp)
target_link_libraries(fap_io_bench PRIVATE fapgen::fap)
fapgen_target_defaults(fap_io_bench)
