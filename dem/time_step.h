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
// a bound that is never below the truth. Velocity-Verlet with viscous
// damping at ratio z is stable for w dt <= 2 (sqrt(1 + z^2) - z), so
//   dt_critical = 2 (sqrt(1 + z^2) - z) / w_max_bound.
// A particle without contacts counts as touching a copy of itself, so that
// a first impact is resolved. The estimate ignores the geometric stiffness
// of the bond law (relative size below f_n/(E_n L) ~ 1e-3).
#pragma once

#include "dem/parameters.h"

namespace swellcheck::dem
{
  struct System;

  /// Bound on the squared highest angular frequency of the contact network
  /// (bonds and touching or candidate frictional contacts).
  double highest_frequency_squared_bound(const System &system, const ContactParameters &contact);

  /// dt_critical as above.
  double critical_time_step(const System &system, const ContactParameters &contact);
} // namespace swellcheck::dem
