// "Crack through the sample", defined: broken bonds that share a particle
// belong to one crack (a crack path between disks breaks a chain of contacts,
// consecutive ones sharing a disk). A crack has run through the sample when
// one crack joins the central region (a broken contact with r/R <= inner, r
// measured from the sample centre to the contact point, R the current sample
// radius; the Simulation uses inner = max(crack_through_centre_radius,
// D_max/R0), so that the central region holds at least the central disk's
// contacts) to the edge (a broken bond of a particle of the outer ring: a disk
// whose edge was within D_max of R0 at the start). This covers a crack
// started at the centre that reaches the edge (swelling) and one started at
// the edge that reaches the centre (shrinkage). Union-find over particles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  class CrackTracker
  {
  public:
    /// on_edge[p]: whether particle p belongs to the outer ring.
    CrackTracker(std::vector<bool> on_edge, double inner);

    /// Books a broken bond between particles i and j (local indices) at
    /// r/R; returns whether some crack now runs through.
    bool add_break(std::uint32_t i, std::uint32_t j, double r_over_R);

    bool through() const { return through_; }

  private:
    std::uint32_t find(std::uint32_t p);

    double inner_;
    bool through_ = false;
    std::vector<std::uint32_t> parent_;
    std::vector<bool> on_edge_;
    std::vector<std::uint8_t> reaches_centre_, reaches_edge_; ///< per root
  };
} // namespace swellcheck::dem
