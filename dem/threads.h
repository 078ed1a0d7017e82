// Threads of the DEM loops (OpenMP). The results do not depend on how many
// run: every parallel loop either writes one result per item, or reduces
// over blocks of a fixed size (reduction_block, not a function of the thread
// count) whose partial results are combined in block order by one thread.
#pragma once

#include <cstddef>

namespace swellcheck::dem
{
  /// Items per block of a deterministic reduction.
  constexpr std::size_t reduction_block = 512;

  /// Items below which a loop runs on one thread: forking costs more than
  /// it saves (the results are the same either way).
  constexpr std::size_t parallel_threshold = 1000;

  /// Number of blocks of reduction_block items covering n items.
  inline std::size_t reduction_blocks(const std::size_t n)
  {
    return (n + reduction_block - 1) / reduction_block;
  }

  /// Sets the threads the DEM loops use from now on; 0 means every core
  /// (available_cores()).
  void set_thread_count(unsigned threads);

  /// Threads the DEM loops use.
  unsigned thread_count();

  /// Cores this process may run on.
  unsigned available_cores();
} // namespace swellcheck::dem
