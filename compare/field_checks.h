// The checks of the two scenes without a gradient: uniform swelling (a
// homothety) and the swelling of a single particle (the paper's Fig. 2).
#pragma once

#include "compare/check.h"
#include "compare/scene_analysis.h"

#include <cstdint>
#include <vector>

namespace swellcheck::compare
{
  struct UniformFieldInput
  {
    std::vector<DemSnapshot> snapshots;
    double swelling_rate      = 0.0;
    double initial_radius     = 0.0;
    double density            = 1.0; ///< of the disks
    double solid_fraction     = 0.85;
    double youngs_modulus     = 1.0; ///< of the sample (its elastic test)
    double normal_yield_force = 1e-3;
  };

  /// A homothety changes no contact action; what remains is the dynamic
  /// lag of a sample set swelling from rest. Checks that the largest force
  /// of every snapshot stays below three times the start-up impulse
  /// rho c |alpha| R0 D_max (c the sample's wave speed), which vanishes with
  /// the rate; a gradient reaches f_n^y instead.
  std::vector<Check> uniform_field_checks(const UniformFieldInput &input);

  /// A scene at alpha = 0, whatever its field: nothing loads the sample, so
  /// nothing moves, no force changes and no bond breaks (the continuum's
  /// stresses stay zero and R = R0). `broken_bonds` is the DEM's count.
  std::vector<Check> unloaded_checks(const std::vector<DemSnapshot> &snapshots, std::size_t broken_bonds,
                                     double normal_yield_force);

  /// One particle swells (alpha > 0) or shrinks: its own bonds turn
  /// compressive (tensile), and the ring of orthoradial bonds around it
  /// tensile (compressive) on average. `particle` is its global id.
  std::vector<Check> single_particle_checks(const DemSnapshot &final_state, std::uint64_t particle,
                                            double swelling_rate);
} // namespace swellcheck::compare
