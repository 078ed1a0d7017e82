// The finite-element model `fe`: a deal.II radial (axisymmetric, r dr
// weighting, hoop strain u/r) updated-Lagrangian solve of the rate problem,
// integrated in time by SUNDIALS ARKode or IDA through deal.II's wrappers.
// This header is plain C++ on purpose (no deal.II): the deal.II class
// RadialFESolver lives in radial_fe_solver.cc, the continuum library's only
// deal.II translation unit.
#pragma once

#include "continuum/paper_solution.h"
#include "continuum/parameters.h"
#include "continuum/results.h"

#include <functional>
#include <vector>

namespace swellcheck::continuum
{
  /// State of the FE solution at one time, at the quadrature points (where
  /// the stresses live and are carried with the material).
  struct FESnapshot
  {
    double              t;
    double              R;               ///< position of the outer node
    unsigned int        points_per_cell; ///< quadrature points per cell
    std::vector<double> X;               ///< material radius of each point
    std::vector<double> r;               ///< current radius of each point
    std::vector<double> weight;          ///< current quadrature weight of r dr
    std::vector<double> sigma_rr;
    std::vector<double> sigma_tt;
    std::vector<double> vertex_X;        ///< material radius of the cell ends, centre first

    /// Stress at current radius r_over_R * R: Lagrange interpolation of the
    /// quadrature values of the containing cell in the material coordinate
    /// (exact for the isoparametric map r(X), of the FE's order for the
    /// stresses).
    StressPoint stress_at_r_over_R(double r_over_R) const;
  };

  struct FESolution
  {
    std::vector<FESnapshot> snapshots; ///< one per requested time
    IntegratorStatistics    statistics;
  };

  /// Runs the FE model with parameters.element_degree, refinements,
  /// integrator, tolerances (or fixed_step_size and integrator_order), from
  /// t = 0 to each of the increasing times (> 0).
  /// Throws std::runtime_error naming the time and the reason if the sample
  /// radius passes parameters.blowup_radius_ratio * R0, if the mesh folds,
  /// or if ARKode / IDA stops (step size collapse, too many steps, Newton
  /// failure). IDA takes no fixed step size (std::invalid_argument), and its
  /// step budget is SUNDIALS' default of 500 per output interval (deal.II
  /// 9.4 does not expose IDA's memory, so max_steps cannot be passed on);
  /// its `steps` statistic counts attempted steps (distinct residual times).
  FESolution solve_radial_fe(const Parameters &parameters, const std::vector<double> &times);

  /// A manufactured test of the spatial operator of the rate-equilibrium
  /// problem on the undeformed mesh: given a prescribed (arbitrary) stress
  /// state and the exact velocity, the body-force rate f and boundary
  /// traction rate are those that make exact_velocity solve
  ///   -(r P)' + Q = r f,  P(R0) = boundary_traction_rate,  v(0) = 0,
  /// P = sigma_rr' + sigma_rr v / r, Q = sigma_tt' + sigma_tt v'
  /// (the rates of rate_exact.md, metric change alpha r / R0 included).
  struct ManufacturedVelocityProblem
  {
    std::function<double(double)> sigma_rr;
    std::function<double(double)> sigma_tt;
    std::function<double(double)> body_force_rate;
    double                        boundary_traction_rate = 0.0;
    std::function<double(double)> exact_velocity;
    std::function<double(double)> exact_velocity_derivative;
  };

  struct ManufacturedVelocityErrors
  {
    unsigned int cells;
    double       h;                    ///< largest cell length
    double       velocity_l2;          ///< (int (v_h - v)^2 r dr)^(1/2)
    double       velocity_h1_seminorm; ///< (int (v_h' - v')^2 r dr)^(1/2)
  };

  ManufacturedVelocityErrors solve_manufactured_velocity(const Parameters &parameters,
                                                         const ManufacturedVelocityProblem &problem);
} // namespace swellcheck::continuum
