# The solver's own benchmarks live in the hydem executable (hydem bench); see bench/log.md.
# Machine-level probes use Google Benchmark (Debian: libbenchmark-dev), built when present.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(parallel_region_bench parallel_region_bench.cpp)
  target_link_libraries(parallel_region_bench PRIVATE solver benchmark::benchmark)
endif()
# The cross-core cache-line hand-off probe the bench scripts print next to `hydem bench`.
find_package(Threads REQUIRED)
add_executable(core_handoff core_handoff.cpp)
target_link_libraries(core_handoff PRIVATE Threads::Threads)
# What writing lines the other core has read costs (the 2-thread boundary, docs/performance.md).
add_executable(shared_line_writes shared_line_writes.cpp)
target_link_libraries(shared_line_writes PRIVATE Threads::Threads)
