# Unit tests of the benchmarks' statistics (bench/common): the figures' one convention.
include(Catch)
add_executable(bench_tests test_percentile.cpp)
target_link_libraries(bench_tests PRIVATE diddy_bench_stats catch_main)
catch_discover_tests(bench_tests TEST_PREFIX "bench: ")
