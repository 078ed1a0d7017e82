#include "dem/threads.h"

#include <omp.h>

#include <thread>

namespace swellcheck::dem
{
  void set_thread_count(const unsigned threads)
  {
    omp_set_num_threads(int(threads == 0 ? available_cores() : threads));
  }

  unsigned thread_count()
  {
    return unsigned(omp_get_max_threads());
  }

  unsigned available_cores()
  {
    const int processors = omp_get_num_procs();
    if (processors > 0)
      return unsigned(processors);
    const unsigned hardware = std::thread::hardware_concurrency();
    return hardware ? hardware : 1u;
  }
} // namespace swellcheck::dem
