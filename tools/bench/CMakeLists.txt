# Google Benchmark micro-benchmarks of the hot paths (`make bench` runs them).
add_executable(bench_hot_paths bench_hot_paths.cpp)
target_link_libraries(bench_hot_paths PRIVATE slamsph_fluid benchmark::benchmark)
