// The paper's closed form, Eq. 8 of El Youssoufi, Delenne & Radjai (2005),
// exactly as published. Compression positive. It is NOT the solution of the
// paper's own rate equations (see continuum/rate_exact.md): at first order
// in alpha t its stress amplitude is twice that solution's in plane stress.
#pragma once

#include "continuum/parameters.h"

namespace swellcheck::continuum
{
  /// Radial and hoop stress at one point.
  struct StressPoint
  {
    double sigma_rr;
    double sigma_tt;
  };

  /// t* = 3 / (2 alpha) where the paper's R(t) is infinite; +infinity for
  /// alpha <= 0 (shrinkage never blows up).
  double paper_blowup_time(const Parameters &parameters);

  /// R = R0 / (1 - 2 alpha t / 3). Throws std::domain_error for t >= t*.
  double paper_radius(const Parameters &parameters, double t);

  /// sigma_rr = E (1 - R0/R)(r/R - 1), sigma_tt = E (1 - R0/R)(2 r/R - 1).
  StressPoint paper_stress(const Parameters &parameters, double t, double r_over_R);

  /// The paper's largest tensile stress, (2/3) E |alpha| t (equal to
  /// E |1 - R0/R| with its R(t)): at the centre for swelling, at the edge
  /// (hoop) for shrinkage.
  double paper_max_tensile_stress(const Parameters &parameters, double t);
} // namespace swellcheck::continuum
