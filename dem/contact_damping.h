// Viscous contact damping at a ratio of critical.
//
// Kind: contact (relative-velocity) damping, not global (absolute-velocity)
// damping. Global damping would resist the rigid-body and the homothetic
// motion of a swelling sample and so create forces under a uniform swelling
// that must leave every contact at rest; contact damping acts only on the
// rate of the contact's own deformation and vanishes for any rigid or
// homothetic motion. For bonds the rate is that of the edge points, which
// includes their motion with the swelling diameters.
//
// Each coefficient is c = 2 z sqrt(k m_eff), with m_eff the effective mass
// of the isolated pair's mode that the spring drives, so z is exactly the
// damping ratio of the pair's normal, tangential (sliding-rolling) and
// twisting modes. The bonds' coefficients are cached (Bonds::damping_*) and
// refreshed when the masses change (Simulation: every series interval).
#pragma once

#include <cmath>

namespace swellcheck::dem
{
  struct DampingCoefficients
  {
    double normal, tangential, rotational;
  };

  /// Effective mass of the normal mode of a pair: m_i m_j / (m_i + m_j).
  inline double normal_mode_mass(const double mass_i, const double mass_j)
  {
    return mass_i * mass_j / (mass_i + mass_j);
  }

  /// Effective mass of the tangential mode driven through two edge points at
  /// distances arm_i, arm_j from the centres: 1 / (1/m_i + 1/m_j
  /// + arm_i^2/I_i + arm_j^2/I_j).
  inline double tangential_mode_mass(const double mass_i, const double mass_j,
                                     const double inertia_i, const double inertia_j,
                                     const double arm_i, const double arm_j)
  {
    return 1.0 / (1.0 / mass_i + 1.0 / mass_j + arm_i * arm_i / inertia_i +
                  arm_j * arm_j / inertia_j);
  }

  /// c = 2 z sqrt(k m_eff): the critical coefficient times the ratio z.
  inline double viscous_coefficient(const double ratio, const double stiffness,
                                    const double effective_mass)
  {
    return 2.0 * ratio * std::sqrt(stiffness * effective_mass);
  }
} // namespace swellcheck::dem
