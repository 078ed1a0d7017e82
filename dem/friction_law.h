// Non-cohesive frictional contact between disks that touch (broken bonds and
// any pair that comes into contact): linear elastic repulsion while the disks
// overlap, normal viscous damping, and a tangential spring capped at
// mu f_n (Coulomb), no cohesion.
//
// The tangential spring's history xi (relative tangential displacement of
// the contact point's material points, j relative to i, along t = z x n) is
// advanced with the drift velocities of the same Verlet step that moved the
// positions, so it is in step with them (no half-step lag, cf. LAMMPS issue
// 4351). In 2D xi is a scalar along t, which turns with the contact.
#pragma once

#include <cmath>

namespace swellcheck::dem
{
  struct FrictionLaw
  {
    double normal_stiffness;
    double tangential_stiffness;
    double friction; ///< mu
  };

  struct FrictionalAction
  {
    bool   touching;
    double elastic_normal_force;   ///< E_n overlap, >= 0 (compression positive)
    double normal_force;           ///< with damping (may turn slightly tensile
                                   ///< at the end of an impact: the linear
                                   ///< spring-dashpot whose restitution is
                                   ///< exp(-pi z / sqrt(1 - z^2)))
    double tangential_force;       ///< on j along t, |f_t| <= mu f_n^elastic
    double tangential_displacement; ///< updated history xi
    double dissipated;             ///< energy removed from the spring by slip
    double energy;                 ///< E_n overlap^2/2 + E_t xi^2/2
  };

  /// overlap = (D_i + D_j)/2 - L; overlap_rate its time derivative;
  /// increment: xi's increment over this step.
  inline FrictionalAction evaluate_frictional_contact(const double overlap,
                                                      const double overlap_rate,
                                                      const double increment,
                                                      const double previous_displacement,
                                                      const double normal_damping,
                                                      const FrictionLaw &law)
  {
    FrictionalAction a{};
    if (!(overlap > 0.0))
      {
        // Separated: the spring lets go; what it held is lost to friction.
        a.touching   = false;
        a.dissipated = 0.5 * law.tangential_stiffness * previous_displacement * previous_displacement;
        return a;
      }
    a.touching             = true;
    a.elastic_normal_force = law.normal_stiffness * overlap;
    a.normal_force         = a.elastic_normal_force + normal_damping * overlap_rate;
    const double trial     = previous_displacement + increment;
    const double limit     = law.friction * a.elastic_normal_force / law.tangential_stiffness;
    a.tangential_displacement = std::fabs(trial) > limit ? std::copysign(limit, trial) : trial;
    a.dissipated = 0.5 * law.tangential_stiffness *
                   (trial * trial - a.tangential_displacement * a.tangential_displacement);
    a.tangential_force = -law.tangential_stiffness * a.tangential_displacement;
    a.energy = 0.5 * (a.elastic_normal_force * overlap +
                      law.tangential_stiffness * a.tangential_displacement * a.tangential_displacement);
    return a;
  }
} // namespace swellcheck::dem
