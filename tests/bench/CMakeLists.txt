# benchmarks (being written)

# Continuum work-precision benchmark, a separate executable on this branch;
# the lead folds it into the single swellcheck-bench target when merging.
add_executable(swellcheck-continuum-bench continuum_bench.cc)
target_link_libraries(swellcheck-continuum-bench PRIVATE swellcheck_continuum benchmark::benchmark_main)
swellcheck_target_defaults(swellcheck-continuum-bench)
