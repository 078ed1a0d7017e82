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
// a bound that is never below the truth. The integrator evaluates the
// viscous damping (ratio z) on the predicted velocity v_n + dt a_n; on a
// damped oscillator this scheme is stable for w dt <= h*(z), the largest
// step whose amplification matrix (3x3, state x, v, a) has spectral radius
// at most 1: h*(0) = 2, h*(0.1) = 1.64, h*(0.3) = 1.13, h*(0.7) = 0.64 (the
// textbook 2 (sqrt(1 + z^2) - z) is for another scheme and overestimates
// it: `swellcheck study stability` found runs at z = 0.3 unstable below it).
// So
//   dt_critical = h*(z) / w_max_bound.
// Known limit: in a network the damping matrix is not proportional to the
// stiffness of the pair modes; the network's stiffest modes oscillate faster
// than one pair and so carry a damping ratio up to about 2 z. Where the
// Gershgorin bound on w is tight and z is large this can put the true limit
// below dt_critical: `swellcheck study stability` finds fraction 1 unstable
// at z = 0.7 (0.9 stable) on the 300-disk sample, stable at z <= 0.3 up to
// fraction 1.25. Such a run is stopped by the instability detection
// (simulation.h), never written out.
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

  /// h*(z): the largest w dt for which the scheme is stable on a damped
  /// oscillator of damping ratio z >= 0 (see above), by bisection on the
  /// spectral radius of its amplification matrix (GSL's polynomial roots).
  double stable_step_frequency_product(double damping_ratio);

  /// dt_critical as above.
  double critical_time_step(const System &system, const ContactParameters &contact);
} // namespace swellcheck::dem
