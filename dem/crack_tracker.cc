#include "dem/crack_tracker.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace swellcheck::dem
{
  CrackTracker::CrackTracker(const std::size_t particles, const double inner, const double outer)
    : inner_(inner)
    , outer_(outer)
    , parent_(particles)
    , min_r_(particles, std::numeric_limits<double>::infinity())
    , max_r_(particles, -std::numeric_limits<double>::infinity())
  {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t(0));
  }

  std::uint32_t CrackTracker::find(std::uint32_t p)
  {
    while (parent_[p] != p)
      {
        parent_[p] = parent_[parent_[p]];
        p = parent_[p];
      }
    return p;
  }

  bool CrackTracker::add_break(const std::uint32_t i, const std::uint32_t j, const double r_over_R)
  {
    const std::uint32_t a = find(i), b = find(j);
    const std::uint32_t root = a;
    if (a != b)
      {
        parent_[b] = a;
        min_r_[a] = std::min(min_r_[a], min_r_[b]);
        max_r_[a] = std::max(max_r_[a], max_r_[b]);
      }
    min_r_[root] = std::min(min_r_[root], r_over_R);
    max_r_[root] = std::max(max_r_[root], r_over_R);
    if (min_r_[root] <= inner_ && max_r_[root] >= outer_)
      through_ = true;
    return through_;
  }
} // namespace swellcheck::dem
