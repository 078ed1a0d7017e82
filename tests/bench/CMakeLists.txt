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

# A lattice sample directory for whole-run measurements (write_lattice_sample.cc).
add_executable(swellcheck-lattice-sample write_lattice_sample.cc)
target_link_libraries(swellcheck-lattice-sample PRIVATE swellcheck_rundir swellcheck_dem)
swellcheck_target_defaults(swellcheck-lattice-sample)
