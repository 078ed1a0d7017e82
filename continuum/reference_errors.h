// Errors of an FE snapshot against the rate-exact reference at the same
// time, measured at the FE quadrature (material) points. Plain C++.
#pragma once

#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"

namespace swellcheck::continuum
{
  struct ReferenceErrors
  {
    double sigma_rr_max_relative; ///< max_q |sigma_rr,h - sigma_rr| / max_q |sigma_rr|
    double sigma_rr_l2_relative;  ///< ||sigma_rr,h - sigma_rr||_{L2(r dr)} / ||sigma_rr||
    double sigma_tt_l2_relative;
    double displacement_l2_relative; ///< ||r_h - r||_{L2(r dr)} / ||r - X||
    double radius_relative;       ///< |R_h - R| / R
  };

  /// Both snapshots must be at the same time (std::invalid_argument otherwise).
  ReferenceErrors compare_to_reference(const FESnapshot &fe, const RateExactSnapshot &reference);
} // namespace swellcheck::continuum
