// Neighbour search for new contacts: a cell grid builds a Verlet list of the
// pairs closer than the sum of their radii plus a skin; the list is rebuilt
// only when the centres' displacements plus the radii's growth since the
// last build could have closed the skin:
//   rebuild when max_p (|x_p - x_p^build| + max(0, r_p - r_p^build)) > skin/2.
#pragma once

#include "dem/particles.h"

#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  class NeighbourGrid
  {
  public:
    explicit NeighbourGrid(double skin);

    /// Sorted keys (pair_key) of all pairs with L < r_i + r_j + skin, and
    /// the build reference for needs_rebuild().
    const std::vector<std::uint64_t> &build(const Particles &particles);

    /// Whether a pair outside the list could now touch.
    bool needs_rebuild(const Particles &particles) const;

    double        skin() const { return skin_; }
    std::uint64_t builds() const { return builds_; }
    std::size_t   memory_bytes() const;

  private:
    double skin_;
    std::uint64_t builds_ = 0;
    std::vector<double> x_at_build_, y_at_build_, radius_at_build_;
    std::vector<std::uint32_t> cell_start_, cell_particles_;
    std::vector<std::uint64_t> pairs_;
  };
  struct System;

  /// Rebuilds the grid if the particles moved or grew beyond its skin, and
  /// then makes the frictional contacts of `system` the candidate pairs that
  /// are not bonds (tangential histories of surviving contacts are kept by
  /// FrictionalContacts::replace). Shared by every loop that steps a System.
  void update_frictional_contacts(System &system, NeighbourGrid &grid);
} // namespace swellcheck::dem
