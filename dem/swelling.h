// Swelling kinetics (DESIGN.md section 1): the rate s_i = dD_i/dt / D_i of
// each particle, and the exact update of the diameters over a step at that
// constant rate, D <- D exp(s dt).
//
// Mass: with LoadingParameters::mass_follows_diameter the areal density is
// kept, m ~ D^2 and I = m D^2/8 ~ D^4, at constant velocity (the added mass
// moves with the particle; its kinetic energy is booked separately). Without
// it, mass and inertia keep their initial values. Quasi-static results do
// not depend on the choice (tests/dem property test).
#pragma once

#include "dem/parameters.h"
#include "dem/particles.h"

#include <cstddef>
#include <vector>

namespace swellcheck::dem
{
  /// The point and the radius the gradient field refers to.
  struct SwellingFrame
  {
    double centre_x, centre_y; ///< sample centre (fixed in time)
    double initial_radius;     ///< R0
  };

  /// Index of the particle nearest the point (ties: the lowest index).
  std::size_t nearest_particle(const Particles &particles, double x, double y);

  /// s_i for every particle, with r_i the current distance to the centre.
  /// `chosen` is the swelling particle of the single-particle field.
  void compute_swelling_rates(const Particles &particles, const LoadingParameters &loading,
                              const SwellingFrame &frame, std::size_t chosen,
                              std::vector<double> &rates);

  /// D_i <- D_i exp(s_i dt); mass and inertia follow if asked. Returns the
  /// kinetic energy the added mass carries (0 if the mass is kept).
  double swell_diameters(Particles &particles, const std::vector<double> &rates, double time_step,
                         bool mass_follows_diameter);
} // namespace swellcheck::dem
