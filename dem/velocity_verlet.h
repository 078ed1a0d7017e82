// Velocity-Verlet for translations and rotations of the disks, split around
// the force evaluation:
//   kick_and_drift:  v += dt/2 F/m, omega += dt/2 T/I (half-step velocities),
//                    predicted v* = v + dt/2 F/m (= v_n + dt a_n, used by the
//                    damping at the next evaluation), x += dt v, theta += dt omega;
//   ... swelling and force evaluation at the new positions ...
//   finish_kick:     v += dt/2 F/m, omega += dt/2 T/I.
#pragma once

#include "dem/system.h"

namespace swellcheck::dem
{
  /// First half kick, velocity prediction and drift.
  void kick_and_drift(System &system, double time_step);

  /// Second half kick with the new loads. Returns the kinetic energy
  /// (translational + rotational) at the end of the step.
  double finish_kick(System &system, double time_step);

  /// Translational + rotational kinetic energy.
  double kinetic_energy(const Particles &particles);
} // namespace swellcheck::dem
