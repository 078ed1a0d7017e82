# Benchmarks (Google Benchmark): measured, never asserted.
add_executable(swellcheck-bench dem_bench.cc)
target_link_libraries(swellcheck-bench PRIVATE swellcheck_dem benchmark::benchmark_main)
swellcheck_target_defaults(swellcheck-bench)
