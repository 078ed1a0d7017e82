// Preparation of the bonded circular sample, the paper's procedure:
//
//   1. place_disks:        N' > N polydisperse disks (D uniform in
//                          [D_min, ratio D_min]) at random, without overlap,
//                          in a loose disk (solid fraction 0.45); or, with
//                          Sample/placement = front, in a dense touching
//                          packing grown by an advancing front
//                          (dem/front_packing.h);
//   2. compact:            a centripetal body force (constant magnitude g
//                          towards the centre) packs them into a round,
//                          non-cohesive, frictional assembly (mu = Sample/
//                          compaction friction) in static equilibrium
//                          (after a front placement a drag on the rigid
//                          motion alone damps the assembly's oscillation as
//                          a whole in that field); the disks are taken in
//                          Z-order (spatial_order.h);
//   3. cut_circle:         keep the N disks nearest the centre: R0 is the
//                          radius of the cut circle;
//   4. switch_on_bonds:    every touching pair is bonded, with the touching
//                          state as the bond's reference, so the bonds carry
//                          the compaction forces; the body force is removed;
//   5. relax:              the bonded sample relaxes to a self-equilibrated
//                          state;
//   6. reset_reference:    velocities and rotations to zero, every bond's
//                          reference set to its current state: every contact
//                          action is then exactly zero.
//
// Stages 2 and 5 stop on a stated physical criterion: the largest unbalanced
// force on a particle (contact forces plus body force) over the mean normal
// contact force below a threshold (1e-3 for the compaction, Sample/
// equilibrium tolerance for the relaxation), checked every few steps. A
// stage that does not get there within its step budget throws, naming the
// stage and the ratio it reached.
//
// Deterministic: GSL's mt19937 seeded by Sample/seed and a fixed order of
// operations on any thread count (dem/threads.h): the same seed gives the
// same sample bit for bit with the same build, on one thread or many.
#pragma once

#include "dem/parameters.h"
#include "dem/sample.h"

#include <gsl/gsl_rng.h>

#include <cstdint>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  /// What one stage did and why it stopped.
  struct PreparationStage
  {
    std::string   name;
    std::string   criterion;           ///< what stopped it, in words
    std::uint64_t steps            = 0;
    double        time             = 0.0; ///< simulated time spent
    double        unbalanced_ratio = 0.0; ///< largest unbalanced / mean contact force at the end
    double        kinetic_energy   = 0.0; ///< at the end
  };

  /// The sample's statistics (sample.json).
  struct SampleStatistics
  {
    std::size_t n_particles = 0;
    std::size_t n_bonds     = 0;
    double      R0          = 0.0;
    /// Area fraction of the disks inside the circle r < R0 - D_max (the bulk,
    /// away from the cut edge), from the exact disk-circle intersections.
    double solid_fraction = 0.0;
    /// The same over the whole circle r < R0.
    double      solid_fraction_whole          = 0.0;
    double      coordination                  = 0.0; ///< 2 bonds / particles
    std::size_t rattlers                      = 0;   ///< particles with fewer than 2 bonds
    double      coordination_without_rattlers = 0.0;
    std::vector<double>      diameter_histogram_edges;
    std::vector<std::size_t> diameter_histogram_counts;
  };

  struct PreparedSample
  {
    Sample                        sample;
    SampleStatistics              statistics;
    std::vector<PreparationStage> stages;
    /// Largest unbalanced force over the mean contact force of the relaxed
    /// bonded sample, just before the reset (the equilibrium it was reset in).
    double residual_unbalanced_ratio = 0.0;
  };

  /// Statistics of a sample whose bonds are its contacts.
  SampleStatistics sample_statistics(const Sample &sample, std::size_t histogram_bins = 10);

  class SamplePreparation
  {
  public:
    SamplePreparation(const SampleParameters &sample, const ContactParameters &contact);

    /// Runs the six stages; throws std::runtime_error if a stage does not
    /// reach its criterion.
    PreparedSample run();

  private:
    void place_disks();
    /// Random sequential addition in a disk of this radius.
    void place_at_random(std::vector<double> diameters, double placement_radius, gsl_rng *rng);
    void compact();
    void cut_circle();
    void switch_on_bonds();
    void relax();
    void reset_reference();

    SampleParameters  sample_parameters_;
    ContactParameters contact_parameters_;
    Sample            sample_;
    PreparedSample    result_;
    double            body_force_ = 0.0; ///< g of stage 2 (per unit mass)
    double            packed_radius_ = 0.0; ///< the compacted assembly's radius, estimated
  };
} // namespace swellcheck::dem
