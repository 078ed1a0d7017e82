// Everything a step of the discrete model works on, as plain arrays: the
// particles, the loads on them, the bonds and the frictional contacts, and
// the per-particle work arrays of the integrator.
#pragma once

#include "dem/bonds.h"
#include "dem/frictional_contacts.h"
#include "dem/particles.h"

#include <vector>

namespace swellcheck::dem
{
  /// What the bond loop reads of a particle, packed into one record (two
  /// cache lines at most instead of one per field); filled per evaluation.
  /// Three aligned groups of four doubles, which the four-bond loop loads
  /// whole and transposes (contact_forces.cc); the last two are padding.
  struct alignas(4 * sizeof(double)) PackedParticle
  {
    double x, y, cos_rotation, sin_rotation;
    double rotation, radius, vx, vy;
    double omega, swelling_rate, unused_0 = 0.0, unused_1 = 0.0;
  };
  static_assert(sizeof(PackedParticle) == 12 * sizeof(double));

  /// What a bond exerts on one of its particles in one evaluation: force,
  /// torque and dU/dD (one 32-byte record, added whole by the gather).
  struct EndLoad
  {
    double fx, fy, torque, energy_per_diameter;
  };

  /// What each bond exerts in one evaluation, written by the vectorised bond
  /// loop and read by the per-particle gather: for bond k, end[2 k] is what
  /// it exerts on i and end[2 k + 1] on j (the entries of
  /// Bonds::incidence, incidence.h), and its zeta and tensile force (-f_n, 0 in
  /// compression). A bond that broke in the evaluation exerts nothing.
  struct BondLoads
  {
    std::vector<EndLoad> end;
    std::vector<double>  zeta, tension;

    void resize(std::size_t bonds);
    std::size_t memory_bytes() const;
  };

  struct System
  {
    Particles          particles;
    ParticleLoads      loads;
    Bonds              bonds;
    FrictionalContacts contacts;
    std::vector<double> swelling_rate; ///< s_i = dD_i/dt / D_i, current
    /// Velocity estimates at the time of the force evaluation (v_n + dt a_n,
    /// second-order accurate), used by the velocity-dependent damping.
    std::vector<double> vx_predicted, vy_predicted, omega_predicted;
    std::vector<PackedParticle> packed;       ///< work array of evaluate_contacts
    BondLoads                   bond_loads;   ///< work array of evaluate_contacts

    /// Sizes the loads and work arrays to the particles (zeros, predicted
    /// velocities = current velocities).
    void resize_work_arrays();
    void set_predicted_velocities_to_current();

    /// Heap bytes held by all arrays (capacities), for memory budgets.
    std::size_t memory_bytes() const;
  };

  /// Heap bytes of a vector's capacity.
  template <typename T>
  std::size_t vector_bytes(const std::vector<T> &v)
  {
    return v.capacity() * sizeof(T);
  }
} // namespace swellcheck::dem
