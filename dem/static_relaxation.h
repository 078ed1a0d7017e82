// Static relaxation: velocity-Verlet with damping from a given state to
// static equilibrium, stopped on a stated physical criterion, the largest
// unbalanced force on a free particle over the mean normal contact force.
// Shared by the sample preparation (with a centripetal body force) and the
// elastic test (with held boundary particles).
#pragma once

#include "dem/contact_forces.h"
#include "dem/neighbour_grid.h"
#include "dem/records.h"
#include "dem/system.h"

#include <cstdint>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  struct RelaxationSettings
  {
    double        time_step_fraction = 0.3;   ///< of the critical time step
    double        tolerance          = 1e-4;  ///< largest unbalanced / mean contact force
    std::uint64_t check_interval     = 50;    ///< steps between two checks
    std::uint64_t step_budget        = 400000;
    double        skin               = 0.2;   ///< neighbour skin (length)
    /// A body force per unit mass of this magnitude towards (centre_x,
    /// centre_y); 0 for none.
    double body_force = 0.0;
    double centre_x = 0.0, centre_y = 0.0;
    /// Particles (local indices) held where they are: they take no step.
    std::vector<std::uint32_t> held;
  };

  struct RelaxationOutcome
  {
    std::uint64_t steps            = 0;
    double        time             = 0.0;
    double        unbalanced_ratio = 0.0;
    double        kinetic_energy   = 0.0;
    std::string   criterion;
    std::vector<ContactRecord> contacts; ///< at the end
  };

  /// Relaxes `system` in place with `law` (whose damping ratio is used for
  /// the critical time step too). Throws std::runtime_error naming `stage`
  /// and the ratio reached if the budget runs out, std::logic_error if a
  /// bond breaks.
  RelaxationOutcome relax_to_equilibrium(System &system, const ContactLaw &law,
                                         const ContactParameters  &contact,
                                         const RelaxationSettings &settings,
                                         const std::string        &stage);
} // namespace swellcheck::dem
