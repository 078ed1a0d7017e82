#include "dem/crack_tracker.h"

#include <numeric>
#include <utility>

namespace swellcheck::dem
{
  CrackTracker::CrackTracker(std::vector<bool> on_edge, const double inner)
    : inner_(inner)
    , parent_(on_edge.size())
    , on_edge_(std::move(on_edge))
    , reaches_centre_(parent_.size(), 0)
    , reaches_edge_(parent_.size(), 0)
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
    if (a != b)
      {
        parent_[b] = a;
        reaches_centre_[a] |= reaches_centre_[b];
        reaches_edge_[a] |= reaches_edge_[b];
      }
    if (r_over_R <= inner_)
      reaches_centre_[a] = 1;
    if (on_edge_[i] || on_edge_[j])
      reaches_edge_[a] = 1;
    if (reaches_centre_[a] && reaches_edge_[a])
      through_ = true;
    return through_;
  }
} // namespace swellcheck::dem
