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
    /// Background viscous damping: a force -drag_rate m v and a torque
    /// -drag_rate I omega on every free particle (on the predicted
    /// velocities, as the contact damping), 1/time; 0 for none. It leaves
    /// the equilibrium where it is (the criterion is on the loads without
    /// it) and damps the long-wavelength modes, which the contact damping
    /// (on relative velocities) barely touches: their damping rate falls as
    /// w^2 / w_max, so the relaxation's step count would grow as the number
    /// of disks instead of its square root.
    double drag_rate = 0.0;
    /// Drag on the free particles' rigid motion alone, 1/time; 0 for none:
    /// their centre-of-mass velocity V and their rigid spin Omega about the
    /// centre of mass (angular momentum, the disks' own spins included, over
    /// the moment of inertia) decay at this rate. Every free particle takes
    /// the force -rate m (V + Omega z x r) and the torque -rate I Omega, r
    /// from the centre of mass: the acceleration field of a rigid body, so
    /// no disk moves relative to the others. It damps the modes neither the
    /// contact damping nor the equilibrium reaches (in the compaction's
    /// fixed central field the assembly oscillates as a whole about the
    /// centre, and a drag on its translation alone would leave it turning).
    double rigid_motion_drag_rate = 0.0;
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

  /// The criterion: the largest |load| on any particle (held ones carry
  /// none) over the mean |f_n| of the contacts that carry a normal force;
  /// infinite if none does.
  double unbalanced_force_ratio(const ParticleLoads &loads, const std::vector<ContactRecord> &contacts);

  /// A drag rate for RelaxationSettings::drag_rate that damps the slowest
  /// elastic modes of a bonded disk of radius R near critically. Their
  /// frequencies are of order c / R, with c = D sqrt(E_n / m) the wave
  /// speed of a lattice of normal springs E_n between disks of mass m at
  /// spacing D (means over `particles`); the rate is 2 c / R. Every faster
  /// mode then decays at half that rate at least, and a relaxation takes a
  /// number of steps of order R / D instead of (R / D)^2.
  double slow_mode_drag_rate(const Particles &particles, double normal_stiffness, double R);

  /// Relaxes `system` in place with `law` (whose damping ratio is used for
  /// the critical time step too). Throws std::runtime_error naming `stage`
  /// and the ratio reached if the budget runs out, std::logic_error if a
  /// bond breaks.
  RelaxationOutcome relax_to_equilibrium(System &system, const ContactLaw &law,
                                         const ContactParameters  &contact,
                                         const RelaxationSettings &settings,
                                         const std::string        &stage);
} // namespace swellcheck::dem
