// Cracks as connected clusters of broken bonds. Two broken bonds belong to
// one crack when they are adjacent: they share a particle, or a particle of
// one was bonded to a particle of the other in the reference state. Sharing
// a particle alone is too strict for a disordered packing: where the crack
// crosses a pore there is no bond to break, and on the paper scenes the
// shared-particle rule cuts a crack that runs from the edge to the centre
// into 25 clusters of at most 4 breaks (closing note of issue 13).
//
// The first break need not start the crack that runs: on paper-shrinkage
// it is a lone edge break, and the crack that runs inward starts elsewhere
// at the edge later; on one 1133-disk seed of paper-swelling the crack that
// runs out starts 2.2 away from the first break, at r/R 0.34, past a gap. So
// two clusters are named: the first break's, and the main crack, the
// cluster that ran farthest in the expected direction among those started
// where failure starts: in the initiation zone (where the continuum's
// tension peaks) or in the failure zone about the first break.
//
// Recomputed here from dem/breaks.csv and the reference contacts,
// independently of the DEM's own stopping rule (dem/crack_tracker.h),
// which the verdict judges.
#pragma once

#include "compare/contact_network.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace swellcheck::compare
{
  /// The reference state's bonds: each particle's bonded neighbours.
  using BondNeighbours = std::unordered_map<std::uint64_t, std::unordered_set<std::uint64_t>>;
  BondNeighbours bond_neighbours(const std::vector<ContactForce> &reference_contacts);

  /// After one break of the run, in time order: the cluster it joined, as
  /// it stood then.
  struct CrackFrontPoint
  {
    double      time     = 0.0;
    std::size_t cluster  = 0;   ///< index into CrackAnalysis::clusters (the end's clusters)
    double      r_over_R = 0.0; ///< that cluster's front then: largest r/R (outward) or smallest (inward)
    std::size_t breaks   = 0;   ///< its broken bonds then
    std::size_t clusters = 0;   ///< clusters in the whole sample then
  };

  /// One cluster at the end of the run.
  struct CrackCluster
  {
    std::vector<std::size_t> breaks; ///< indices into the breaks given, by time
    double      first_time = 0.0;
    Point       first_position;
    double      first_r_over_R = 0.0;
    double      r_over_R_min = 0.0, r_over_R_max = 0.0;
    /// How far it ran from its first break in the expected direction, in
    /// r/R: outward (front - start) or inward (start - front).
    double      advance = 0.0;
    double      reach   = 0.0; ///< largest distance of its breaks to its first break
    /// The crack's arms: the connected pieces of the cluster left when its
    /// breaks within `arm_radius` of its first break are removed. A straight
    /// crack through its start has 2, a star of k radial cracks k, a crack
    /// that never left the start's neighbourhood 0.
    std::size_t arms = 0;
  };

  struct CrackAnalysis
  {
    std::vector<CrackFrontPoint> front;    ///< after each break
    std::vector<CrackCluster>    clusters; ///< at the end, by first break: [0] holds the run's first break
    static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    /// The cluster started in the initiation zone or the failure zone that
    /// advanced farthest; `none` if no cluster started there.
    std::size_t main = none;
  };

  struct CrackGeometry
  {
    bool   outward = true;  ///< swelling: cracks start at the centre and run out; shrinkage: inward
    double zone_bound = 0.3; ///< the initiation zone: r/R <= this (outward) or >= this (inward)
    double arm_radius = 1.0; ///< see CrackCluster::arms
    /// The failure zone: the disk of this radius about the run's first
    /// break (0: none).
    double failure_zone_radius = 0.0;
  };

  /// Clusters, main crack and front. Empty for no breaks.
  CrackAnalysis analyse_cracks(const std::vector<BreakEvent> &breaks, const BondNeighbours &neighbours,
                               const CrackGeometry &geometry);
} // namespace swellcheck::compare
