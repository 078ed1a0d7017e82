// Threads of the DEM loops (OpenMP). The results do not depend on how many
// run: every parallel loop either writes one result per item, or reduces
// over blocks of a fixed size (reduction_block, not a function of the thread
// count) whose partial results are combined in block order by one thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace swellcheck::dem
{
  /// Items per block of a deterministic reduction.
  constexpr std::size_t reduction_block = 512;

  /// Particles below which a loop runs on one thread: forking costs more
  /// than it saves (the results are the same either way). Measured
  /// (DemThreadScaling, 2 threads against 1): 0.65x at 1133 disks, 1.26x at
  /// 4000, 1.8x at 20000.
  constexpr std::size_t parallel_threshold = 3000;

  /// Number of blocks of reduction_block items covering n items.
  inline std::size_t reduction_blocks(const std::size_t n)
  {
    return (n + reduction_block - 1) / reduction_block;
  }

  /// Threads the DEM loops use.
  unsigned thread_count();

  /// Whether a loop over n items forks: n at least parallel_threshold and
  /// more than one thread. A loop that does not runs inline, where it
  /// vectorises (an OpenMP region's outlined body often does not).
  inline bool run_in_parallel(const std::size_t n)
  {
    return n >= parallel_threshold && thread_count() > 1;
  }

  /// body(k) for k in [begin, end): the one compiled copy of a
  /// for_each_index loop, run whole or by each thread on its share. The
  /// calls are independent (for_each_index's contract): said to the
  /// compiler, which then vectorises the loop without proving that the
  /// arrays do not alias.
  template <typename Body>
  [[gnu::noinline]] void for_index_range(Body &body, const std::size_t begin, const std::size_t end)
  {
#pragma omp simd
    for (std::size_t k = begin; k < end; ++k)
      body(k);
  }

  /// body(begin, end) over shares of [0, n) that together cover it, on the
  /// DEM's threads when n is large enough: for_each_index by ranges, for a
  /// loop written in a function whose restrict parameters let it vectorise.
  /// The items must be independent (each writes only its own).
  template <typename Body>
  void for_each_range(const std::size_t n, Body &&body)
  {
    if (!run_in_parallel(n))
      {
        body(std::size_t(0), n);
        return;
      }
    const long long shares = (long long)thread_count();
#pragma omp parallel for schedule(static)
    for (long long share = 0; share < shares; ++share)
      body(n * std::size_t(share) / std::size_t(shares), n * std::size_t(share + 1) / std::size_t(shares));
  }

  /// body(k) for every k < n, on the DEM's threads when n is large enough.
  /// The calls must be independent (each writes only its own items). Forked
  /// or not, the same compiled loop does the work.
  template <typename Body>
  void for_each_index(const std::size_t n, Body &&body)
  {
    for_each_range(n, [&](const std::size_t begin, const std::size_t end) { for_index_range(body, begin, end); });
  }

  /// body(begin, end) over block `block` of n items (sum_over_blocks).
  template <typename Body>
  [[gnu::noinline]] double block_partial(Body &body, const std::size_t n, const std::size_t block)
  {
    const std::size_t begin = block * reduction_block;
    return body(begin, std::min(n, begin + reduction_block));
  }

  /// body(block), the one compiled copy for_each_block calls.
  template <typename Body>
  [[gnu::noinline]] void run_block(Body &body, const std::size_t block)
  {
    body(block);
  }

  /// body(block) for every block in [0, blocks), on the DEM's threads if
  /// `in_parallel`, else inline. The blocks must be independent (each
  /// writes only its own results). Both paths call one compiled copy of the
  /// body (run_block is not inlined), so a block's results have the same
  /// bits forked or not; the serial path does not pay for an OpenMP region
  /// (measured: 9% of a step at 1133 disks when sum_over_blocks did).
  template <typename Body>
  void for_each_block(const std::size_t blocks, const bool in_parallel, Body &&body)
  {
    if (!in_parallel)
      {
        for (std::size_t block = 0; block < blocks; ++block)
          run_block(body, block);
        return;
      }
    const long long count = (long long)blocks;
#pragma omp parallel for schedule(static)
    for (long long block = 0; block < count; ++block)
      run_block(body, std::size_t(block));
  }

  /// The sum over blocks of body(begin, end), which returns the partial
  /// result of items [begin, end) (and may update those items; its loop
  /// vectorises under `#pragma omp simd reduction(+ : ...)`): the blocks
  /// run on the DEM's threads, their partial results are added in block
  /// order, so the sum has the same bits for any thread count.
  template <typename Body>
  double sum_over_blocks(const std::size_t n, Body &&body)
  {
    const std::size_t   blocks = reduction_blocks(n);
    std::vector<double> partial(blocks);
    for_each_block(blocks, run_in_parallel(n),
                   [&](const std::size_t block) { partial[block] = block_partial(body, n, block); });
    double sum = 0.0;
    for (const double value : partial)
      sum += value;
    return sum;
  }

  /// Sets the threads the DEM loops use from now on; 0 means every core
  /// (available_cores()).
  void set_thread_count(unsigned threads);


  /// Cores this process may run on.
  unsigned available_cores();

  /// At most `threads` threads while it lives (the count before it after).
  class ThreadLimit
  {
  public:
    explicit ThreadLimit(const unsigned threads)
      : before_(thread_count())
    {
      set_thread_count(std::min(before_, std::max(1u, threads)));
    }
    ~ThreadLimit() { set_thread_count(before_); }
    ThreadLimit(const ThreadLimit &) = delete;
    ThreadLimit &operator=(const ThreadLimit &) = delete;

  private:
    unsigned before_;
  };
} // namespace swellcheck::dem
