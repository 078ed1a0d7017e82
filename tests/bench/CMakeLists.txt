# benchmarks (being written)
