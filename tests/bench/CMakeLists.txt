# Google Benchmark executable: built with the project, never run by ctest.
# Run it on a Release build: build/tests/bench/swellcheck-bench
add_executable(swellcheck-bench
  continuum_bench.cc
  dem_bench.cc
  preparation_bench.cc
  scene_bench.cc
)
target_link_libraries(swellcheck-bench PRIVATE swellcheck_pipeline benchmark::benchmark_main)
swellcheck_target_defaults(swellcheck-bench)
