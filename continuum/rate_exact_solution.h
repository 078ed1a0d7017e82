// The solution of the paper's stated rate equations (Eqs. 4-7 with the
// equilibrium differentiated along material points), derived in
// continuum/rate_exact.md:
//  - at first order in alpha t in closed form (the thermoelastic disk with
//    eigenstrain alpha t X / R0);
//  - at finite alpha t by a Chebyshev collocation in the material radius X
//    integrated in time by GSL's rk8pd at tight tolerance. It shares no code
//    with the finite-element solve, converges spectrally in space, and is
//    the reference of the FE convergence tests.
// Plain C++ and GSL, no deal.II.
#pragma once

#include "continuum/paper_solution.h"
#include "continuum/parameters.h"
#include "continuum/results.h"

#include <vector>

namespace swellcheck::continuum
{
  // ---- first order in alpha t (closed form) ------------------------------

  /// sigma_rr = (E' alpha t / 3)(X/R0 - 1), sigma_tt = (E' alpha t / 3)(2 X/R0 - 1)
  /// with E' = E (plane stress) or E / (1 - nu^2) (plane strain); X/R0 = r/R
  /// at this order.
  StressPoint first_order_stress(const Parameters &parameters, double t,
                                 double r_over_R);

  /// R = R0 (1 + 2 alpha t / 3): the paper's R(t) to first order, independent
  /// of nu and of the plane model.
  double first_order_radius(const Parameters &parameters, double t);

  /// Radial displacement of the material point X:
  /// u = (alpha t / (3 R0)) X [(1 + nu') X + (1 - nu') R0]  (depends on nu).
  double first_order_displacement(const Parameters &parameters, double t,
                                  double X);

  // ---- finite alpha t (spectral reference) --------------------------------

  /// State of the disk at one time, on the Chebyshev-Lobatto nodes of the
  /// material radius X in [0, R0].
  struct RateExactSnapshot
  {
    double              t;
    double              R; ///< current sample radius r(X = R0)
    std::vector<double> X;
    std::vector<double> r; ///< current radius of the material point X
    std::vector<double> sigma_rr;
    std::vector<double> sigma_tt;

    /// Spectral (barycentric) interpolation at the material radius X.
    StressPoint stress_at_material(double X) const;
    double      position_at_material(double X) const;
    /// Material radius whose current radius is r_over_R * R (Newton).
    double      material_at_r_over_R(double r_over_R) const;
    StressPoint stress_at_r_over_R(double r_over_R) const;
  };

  struct RateExactSolution
  {
    std::vector<RateExactSnapshot> snapshots; ///< one per requested time
    IntegratorStatistics           statistics;
  };

  /// Integrates from t = 0 (stress free, r = X) to each of the increasing
  /// times (> 0) with parameters.collocation_points Chebyshev intervals.
  /// Throws std::runtime_error, naming the time, if R exceeds
  /// parameters.blowup_radius_ratio * R0 (finite-time blow-up of swelling),
  /// if the rate-equilibrium operator becomes singular, or if the step size
  /// collapses.
  /// reference_relative_tolerance: GSL rk8pd tolerance on the scaled state
  /// (relative, and absolute against the stress scale |alpha| t_end / 3).
  RateExactSolution solve_rate_exact(const Parameters          &parameters,
                                     const std::vector<double> &times,
                                     double reference_relative_tolerance = 1e-12);
} // namespace swellcheck::continuum
