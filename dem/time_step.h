// The critical time step of velocity-Verlet for the contact network, written
// once.
//
// Each contact is a sum of three rank-one springs (normal, tangential through
// the edge points, twisting), whose isolated-pair eigenfrequencies are
//   w_n^2 = E_n (1/m_i + 1/m_j)
//   w_t^2 = E_t (1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j)   (a: edge-point arms)
//   w_g^2 = E_gamma (1/I_i + 1/I_j)                       (I = m D^2/8)
// For a network, x.Kx <= sum_c w_c^2 |x_(i,j)|^2 in mass-weighted
// coordinates, so the highest frequency obeys
//   w_max^2 <= max over particles p of sum over contacts c of p of
//              (w_n^2 + w_t^2 + w_g^2),
// a bound that is never below the truth. The damping matrix has the same
// structure with c = 2 z sqrt(k m_eff) (contact_damping.h) in place of k,
// and c / m_eff = 2 z w, so the largest damping rate gamma of any mode
// (x.Cx / x.Mx) obeys
//   gamma_max <= max over p of sum over c of p of 2 z (w_n + w_t + w_g)
// (a frictional contact damps its normal spring only).
//
// The integrator evaluates the damping on the predicted velocity
// v_n + dt a_n. On one mode x'' = -w^2 x - gamma x' the scheme's 3x3
// amplification matrix (state x, v, a) has spectral radius <= 1 exactly when
//   (w dt / 2)^2 + gamma dt <= 1
// (tests/dem/two_disk_dynamics_test.cc checks this against the matrix); at
// damping ratio z (gamma = 2 z w) that is w dt <= 2 (sqrt(1 + 4 z^2) - 2 z):
// 2, 1.64, 1.13, 0.64 at z = 0, 0.1, 0.3, 0.7. (The textbook
// 2 (sqrt(1 + z^2) - z) is for damping on the half-step velocity; here it
// would be 31% too large at z = 0.3.) The condition grows with w and with
// gamma, so the two bounds above together give a step at which every mode
// of the undamped network, with its damping rate x.Cx / x.Mx, is stable
// (modes that a non-proportional damping couples are outside this argument;
// `swellcheck study stability` and tests/dem test it on samples):
//   dt_critical = 2 / (gamma_b + sqrt(gamma_b^2 + w_b^2)).
// For one pair it is the exact limit. In a network it is safe where the
// pair's own limit h(z) / w_b is not: the network's stiffest modes carry a
// larger damping ratio than one pair (`swellcheck study stability`: with
// h(z) / w_b, fraction 1 was unstable at z = 0.5 and 0.7 on 300 disks).
// A particle without contacts counts as touching a copy of itself, so that
// a first impact is resolved. The estimate ignores the geometric stiffness
// of the bond law (relative size below f_n/(E_n L) ~ 1e-3).
#pragma once

#include "dem/parameters.h"

namespace swellcheck::dem
{
  struct System;

  /// The bounds w_b^2 (on the squared frequencies) and gamma_b (on the
  /// damping rates) above, over the bonds and the touching or candidate
  /// frictional contacts.
  struct FrequencyBounds
  {
    double stiffness; ///< w_b^2
    double damping;   ///< gamma_b
  };
  FrequencyBounds frequency_bounds(const System &system, const ContactParameters &contact);

  /// The largest dt with (w dt / 2)^2 + gamma dt <= 1.
  double stable_time_step(double frequency_squared, double damping_rate);

  /// h(z) = 2 (sqrt(1 + 4 z^2) - 2 z): the largest w dt at damping ratio z.
  double stable_step_frequency_product(double damping_ratio);

  /// dt_critical as above.
  double critical_time_step(const System &system, const ContactParameters &contact);
} // namespace swellcheck::dem
