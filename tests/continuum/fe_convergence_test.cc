// Convergence of the `fe` model: in space against the rate-exact reference
// (alpha t = 0.2, where the velocity is not polynomial, so no FE space
// contains it), in time with fixed ARKode steps, adaptive ARKode error
// against tolerance, and a manufactured non-polynomial velocity for the
// spatial operator. Observed orders are asserted in a band around the
// theoretical order.
#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"
#include "continuum/reference_errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

namespace swellcheck::continuum
{
  namespace
  {
    Parameters at_alpha_t(const double alpha_t)
    {
      // alpha = 1e-5: the rate these orders and tolerances were measured at.
      Parameters parameters;
      parameters.swelling_rate = 1e-5;
      parameters.end_time      = alpha_t / parameters.swelling_rate;
      return parameters;
    }

    /// Observed orders log2(e_k / e_{k+1}) for errors on meshes (or steps)
    /// halved from one entry to the next.
    std::vector<double> observed_orders(const std::vector<double> &errors)
    {
      std::vector<double> orders;
      for (std::size_t k = 0; k + 1 < errors.size(); ++k)
        orders.push_back(std::log2(errors[k] / errors[k + 1]));
      return orders;
    }

    void expect_orders_in_band(const std::vector<double> &errors, const double order,
                               const double half_width, const std::string &what)
    {
      const auto orders = observed_orders(errors);
      for (std::size_t k = 0; k < orders.size(); ++k)
        {
          EXPECT_GT(orders[k], order - half_width) << what << ", step " << k;
          EXPECT_LT(orders[k], order + half_width) << what << ", step " << k;
        }
      std::ostringstream line;
      line << what << ": errors" << std::scientific << std::setprecision(3);
      for (const double e : errors)
        line << ' ' << e;
      line << " | orders" << std::fixed << std::setprecision(3);
      for (const double o : orders)
        line << ' ' << o;
      std::cout << line.str() << '\n';
    }
  } // namespace

  TEST(FEConvergence, SpaceAgainstRateExact)
  {
    // alpha t = 0.2; explicit ARKode at rtol 1e-12 keeps the time error
    // (< 1e-11) below the smallest spatial error measured (P2's R at 64
    // cells, ~6e-14 relative: R is integrated with its own rtol-controlled
    // error ~1e-14, see AdaptiveErrorBelowTolerance).
    // Theory for degree p: stresses (derivatives) O(h^p), displacement in
    // L2 O(h^(p+1)), the edge node R O(h^(2p)) (nodal superconvergence of 1D
    // Galerkin). Band +-0.25 around each order, on four mesh halvings from
    // 4 to 64 cells (2 cells are pre-asymptotic for P1's hoop stress).
    Parameters p = at_alpha_t(0.2);
    p.integrator         = TimeIntegrator::arkode_explicit;
    p.relative_tolerance = 1e-12;
    const auto reference = solve_rate_exact(p, {p.end_time}).snapshots.back();
    for (const unsigned int degree : {1u, 2u})
      {
        std::vector<double> stress, hoop, displacement, radius;
        for (unsigned int refinements = 2; refinements <= 6; ++refinements)
          {
            p.element_degree = degree;
            p.refinements    = refinements;
            const auto errors =
              compare_to_reference(solve_radial_fe(p, {p.end_time}).snapshots.back(), reference);
            stress.push_back(errors.sigma_rr_l2_relative);
            hoop.push_back(errors.sigma_tt_l2_relative);
            displacement.push_back(errors.displacement_l2_relative);
            radius.push_back(errors.radius_relative);
          }
        const std::string P = "P" + std::to_string(degree);
        expect_orders_in_band(stress, degree, 0.25, P + " sigma_rr L2");
        expect_orders_in_band(hoop, degree, 0.25, P + " sigma_tt L2");
        expect_orders_in_band(displacement, degree + 1.0, 0.25, P + " displacement L2");
        expect_orders_in_band(radius, 2.0 * degree, 0.25, P + " R");
      }
  }

  TEST(FEConvergence, TimeWithFixedExplicitSteps)
  {
    // alpha t = 0.5, P3 on 32 cells: the edge position R has a spatial error
    // ~1e-15 (superconvergent), so its error against the reference is the
    // time error alone. ARKode explicit tables of order 2, 3, 4 with fixed
    // steps T/N, N = 4..64: observed order in +-0.25 of the table's order.
    Parameters p = at_alpha_t(0.5);
    p.element_degree = 3;
    p.refinements    = 5;
    p.integrator     = TimeIntegrator::arkode_explicit;
    const auto reference = solve_rate_exact(p, {p.end_time}).snapshots.back();
    for (const unsigned int order : {2u, 3u, 4u})
      {
        std::vector<double> errors;
        for (const unsigned int steps : {4u, 8u, 16u, 32u, 64u})
          {
            if (order == 4 && steps == 64)
              continue; // error reaches 3e-11, too close to round-off for an order
            p.integrator_order = order;
            p.fixed_step_size  = p.end_time / steps;
            errors.push_back(
              compare_to_reference(solve_radial_fe(p, {p.end_time}).snapshots.back(), reference)
                .radius_relative);
          }
        expect_orders_in_band(errors, order, 0.25, "explicit order " + std::to_string(order) + " R");
      }
  }

  TEST(FEConvergence, TimeWithFixedImplicitSteps)
  {
    // Same for ARKode's DIRK tables of order 2 and 3 (Newton with SPGMR),
    // N = 32..256 steps: with fewer, larger steps the unpreconditioned
    // Newton-Krylov solve does not converge and the run stops with an
    // exception (see StabilityTest).
    Parameters p = at_alpha_t(0.5);
    p.element_degree = 3;
    p.refinements    = 5;
    p.integrator     = TimeIntegrator::arkode_implicit;
    const auto reference = solve_rate_exact(p, {p.end_time}).snapshots.back();
    for (const unsigned int order : {2u, 3u})
      {
        std::vector<double> errors;
        for (const unsigned int steps : {32u, 64u, 128u, 256u})
          {
            p.integrator_order = order;
            p.fixed_step_size  = p.end_time / steps;
            errors.push_back(
              compare_to_reference(solve_radial_fe(p, {p.end_time}).snapshots.back(), reference)
                .radius_relative);
          }
        expect_orders_in_band(errors, order, 0.25, "implicit order " + std::to_string(order) + " R");
      }
  }

  TEST(FEConvergence, AdaptiveErrorBelowTolerance)
  {
    // Adaptive ARKode and IDA: the global relative error of R at alpha t = 0.5 must
    // not exceed the requested relative tolerance (non-stiff problem over
    // one time scale 1/alpha, errors do not grow). P3 on 32 cells: spatial
    // error of R ~1e-15, below every tolerance tried.
    Parameters p = at_alpha_t(0.5);
    p.element_degree = 3;
    p.refinements    = 5;
    const auto reference = solve_rate_exact(p, {p.end_time}).snapshots.back();
    for (const auto integrator : {TimeIntegrator::arkode_explicit, TimeIntegrator::arkode_implicit,
                                  TimeIntegrator::ida})
      for (const double tolerance : {1e-4, 1e-6, 1e-8, 1e-10})
        {
          p.integrator         = integrator;
          p.relative_tolerance = tolerance;
          const auto fe        = solve_radial_fe(p, {p.end_time});
          const double error   = compare_to_reference(fe.snapshots.back(), reference).radius_relative;
          EXPECT_LE(error, tolerance) << to_string(integrator) << " rtol " << tolerance;
        }
  }

  TEST(FEConvergence, ManufacturedNonPolynomialVelocity)
  {
    // v(r) = a R0 sin(3 r / R0) (not in any polynomial space) with a
    // prescribed, non-equilibrated, non-polynomial stress state, so every
    // term of the rate operator (elastic, metric change, both convective
    // terms) is exercised; f and the edge traction rate follow from the
    // strong form. Theory: L2 error O(h^(p+1)), H1 seminorm O(h^p); band
    // +-0.25, four mesh halvings, degrees 1..3.
    Parameters p;
    const double R0 = p.initial_radius, a = 3e-6, k = 3.0 / R0;
    const double C = p.youngs_modulus / (1.0 - p.poisson_ratio * p.poisson_ratio), nu = p.poisson_ratio;
    const double g = p.swelling_rate / R0; // metric change s_dot = g r
    const auto v   = [=](double r) { return a * R0 * std::sin(k * r); };
    const auto dv  = [=](double r) { return a * R0 * k * std::cos(k * r); };
    const auto d2v = [=](double r) { return -a * R0 * k * k * std::sin(k * r); };
    const auto srr  = [=](double r) { return 0.05 * std::cos(2.0 * r / R0); };
    const auto dsrr = [=](double r) { return -0.1 / R0 * std::sin(2.0 * r / R0); };
    const auto stt  = [=](double r) { return 0.03 * std::exp(r / R0); };
    const auto P = [=](double r) {
      return -C * (dv(r) + nu * v(r) / r) + C * (1 + nu) * g * r + srr(r) * v(r) / r;
    };
    const auto dP = [=](double r) {
      return -C * (d2v(r) + nu * (dv(r) / r - v(r) / (r * r))) + C * (1 + nu) * g +
             dsrr(r) * v(r) / r + srr(r) * (dv(r) / r - v(r) / (r * r));
    };
    const auto Q = [=](double r) {
      return -C * (v(r) / r + nu * dv(r)) + C * (1 + nu) * g * r + stt(r) * dv(r);
    };
    ManufacturedVelocityProblem problem;
    problem.sigma_rr                  = srr;
    problem.sigma_tt                  = stt;
    problem.body_force_rate           = [=](double r) { return (Q(r) - P(r) - r * dP(r)) / r; };
    problem.boundary_traction_rate    = P(R0);
    problem.exact_velocity            = v;
    problem.exact_velocity_derivative = dv;
    for (const unsigned int degree : {1u, 2u, 3u})
      {
        std::vector<double> l2, h1;
        for (unsigned int refinements = 2; refinements <= 6; ++refinements)
          {
            p.element_degree  = degree;
            p.refinements     = refinements;
            const auto errors = solve_manufactured_velocity(p, problem);
            l2.push_back(errors.velocity_l2);
            h1.push_back(errors.velocity_h1_seminorm);
          }
        const std::string P_name = "MMS P" + std::to_string(degree);
        expect_orders_in_band(l2, degree + 1.0, 0.25, P_name + " velocity L2");
        expect_orders_in_band(h1, degree, 0.25, P_name + " velocity H1");
      }
  }
} // namespace swellcheck::continuum
