// Energy bookkeeping of a run, consistent with the integrator:
//   kinetic + elastic (bonds, frictional springs)
//   + dissipated (damping, friction slip, bond rupture)
//   - work of swelling - kinetic energy of added mass - E(0)  =  residual.
// Work of swelling is integrated by the trapezoidal rule on dU/dD (the force
// conjugate to the diameters, from the same evaluations Verlet uses) times
// the exact diameter increments; damping dissipation by the trapezoidal rule
// on the power of the damping forces. Velocity-Verlet conserves only a
// shadow energy, so the residual is not round-off: it is O(dt^2) (see the
// convergence test of its observed order), plus a first-order jump at each
// rupture step.
#pragma once

#include "dem/contact_forces.h"

namespace swellcheck::dem
{
  struct EnergyLedger
  {
    double kinetic                 = 0.0;
    double elastic_bonds           = 0.0;
    double elastic_frictional      = 0.0;
    double dissipated_by_damping   = 0.0;
    double dissipated_by_friction  = 0.0;
    double released_by_breaking    = 0.0;
    double work_of_swelling        = 0.0;
    double kinetic_of_mass_change  = 0.0;
    double initial_total           = 0.0;

    /// Starts the books from the state at t = 0.
    void start(double kinetic_energy, const ContactEvaluation &evaluation);

    /// Books one step: `previous` and `current` are the evaluations at its
    /// ends; work_of_swelling_step and added_kinetic come from the swelling.
    void book_step(double kinetic_energy, const ContactEvaluation &previous,
                   const ContactEvaluation &current, double time_step,
                   double work_of_swelling_step, double added_kinetic);

    double mechanical() const { return kinetic + elastic_bonds + elastic_frictional; }
    double dissipated() const
    {
      return dissipated_by_damping + dissipated_by_friction + released_by_breaking;
    }
    double residual() const
    {
      return mechanical() + dissipated() - work_of_swelling - kinetic_of_mass_change - initial_total;
    }
  };
} // namespace swellcheck::dem
