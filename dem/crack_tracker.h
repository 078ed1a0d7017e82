// "Crack through the sample", defined: broken bonds that share a particle
// belong to one crack (a crack path between disks breaks a chain of contacts,
// consecutive ones sharing a disk). A crack has run through the sample when
// one crack joins the central region (a broken contact with r/R <= inner) to
// the edge region (one with r/R >= outer), r measured from the sample centre
// to the contact point and R the current sample radius. This covers a crack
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
    CrackTracker(std::size_t particles, double inner, double outer);

    /// Books a broken bond between particles i and j (local indices) at
    /// r/R; returns whether some crack now runs through.
    bool add_break(std::uint32_t i, std::uint32_t j, double r_over_R);

    bool through() const { return through_; }

  private:
    std::uint32_t find(std::uint32_t p);

    double inner_, outer_;
    bool through_ = false;
    std::vector<std::uint32_t> parent_;
    std::vector<double> min_r_, max_r_; ///< per root: extremes of r/R of its breaks
  };
} // namespace swellcheck::dem
