// Invariances of the continuum models and which quantities depend on nu.
#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"
#include "continuum/reference_errors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::continuum
{
  namespace
  {
    Parameters at_alpha_t(const double alpha_t)
    {
      Parameters parameters;
      parameters.end_time = std::abs(alpha_t / parameters.swelling_rate);
      if (alpha_t < 0.0)
        parameters.swelling_rate = -parameters.swelling_rate;
      return parameters;
    }
  } // namespace

  TEST(ContinuumProperties, StressesScaleWithEAndGeometryDoesNot)
  {
    // E only sets the stress scale: the FE state is linear in E with the
    // geometry unchanged. Tolerance 1e-9 relative: each run is controlled
    // to rtol 1e-10 independently, so the two differ at that level.
    Parameters soft = at_alpha_t(0.3), stiff = soft;
    stiff.youngs_modulus = 7.0;
    const auto a = solve_radial_fe(soft, {soft.end_time}).snapshots.back();
    const auto b = solve_radial_fe(stiff, {stiff.end_time}).snapshots.back();
    EXPECT_NEAR(a.R, b.R, 1e-9 * a.R);
    for (std::size_t q = 0; q < a.sigma_rr.size(); q += 7)
      {
        EXPECT_NEAR(7.0 * a.sigma_rr[q], b.sigma_rr[q], 1e-9 * 7.0 * std::abs(a.sigma_rr.front()));
        EXPECT_NEAR(7.0 * a.sigma_tt[q], b.sigma_tt[q], 1e-9 * 7.0 * std::abs(a.sigma_rr.front()));
      }
  }

  TEST(ContinuumProperties, OnlyAlphaTimesTAndRelativeRadiusMatter)
  {
    // (alpha, t, R0) -> (2 alpha, t/2, R0/4): same alpha t, lengths scaled.
    // rate-exact, 1e-10 relative (its own accuracy, see rate_exact_test).
    Parameters p = at_alpha_t(0.4), q = p;
    q.swelling_rate = 2.0 * p.swelling_rate;
    q.end_time      = p.end_time / 2.0;
    q.initial_radius = p.initial_radius / 4.0;
    const auto a = solve_rate_exact(p, {p.end_time}).snapshots.back();
    const auto b = solve_rate_exact(q, {q.end_time}).snapshots.back();
    EXPECT_NEAR(a.R / p.initial_radius, b.R / q.initial_radius, 1e-10);
    for (const double rho : {0.0, 0.4, 1.0})
      EXPECT_NEAR(a.stress_at_r_over_R(rho).sigma_tt, b.stress_at_r_over_R(rho).sigma_tt,
                  1e-10 * std::abs(a.sigma_rr.front()));
  }

  TEST(ContinuumProperties, DiscreteEquilibriumIsPreserved)
  {
    // The FE rate problem is the time derivative of the discrete weak
    // equilibrium, so G_h(w) = 0 is an invariant. With w = r (in every FE
    // space, zero at the centre) it reads sum_q (sigma_rr + sigma_tt) r dr = 0.
    // It holds to the integration tolerance: asserted at 100 rtol of the
    // stress scale, for swelling and shrinkage.
    for (const double alpha_t : {0.4, -0.4})
      {
        Parameters p = at_alpha_t(alpha_t);
        p.relative_tolerance = 1e-10;
        const auto s = solve_radial_fe(p, {p.end_time}).snapshots.back();
        double trace = 0.0, magnitude = 0.0;
        for (std::size_t q = 0; q < s.sigma_rr.size(); ++q)
          {
            trace += (s.sigma_rr[q] + s.sigma_tt[q]) * s.weight[q];
            magnitude += (std::abs(s.sigma_rr[q]) + std::abs(s.sigma_tt[q])) * s.weight[q];
          }
        EXPECT_LT(std::abs(trace), 100.0 * p.relative_tolerance * magnitude) << "alpha t " << alpha_t;
      }
  }

  TEST(ContinuumProperties, WhatDependsOnPoissonsRatio)
  {
    // First order (closed form, checked in closed_forms_test): plane-stress
    // stresses and R are nu-independent; the displacement inside is not;
    // plane-strain stresses scale with 1/(1 - nu^2). The solution of the
    // rate equations inherits this up to O(alpha t) relative corrections:
    // at alpha t = 0.005 and 0.01 the nu-sensitivity of the plane-stress
    // stress must halve with alpha t (order 1 within +-0.1), i.e. nu enters
    // plane-stress stresses only through the finite-alpha t terms.
    const auto sensitivity = [](const double alpha_t, const PlaneModel plane) {
      Parameters a = at_alpha_t(alpha_t), b = a;
      a.plane = b.plane = plane;
      a.poisson_ratio   = 0.0;
      b.poisson_ratio   = 0.4;
      const auto sa = solve_rate_exact(a, {a.end_time}).snapshots.back();
      const auto sb = solve_rate_exact(b, {b.end_time}).snapshots.back();
      struct
      {
        double stress, radius, displacement;
      } result{std::abs(sb.sigma_rr.front() / sa.sigma_rr.front() - 1.0),
               std::abs(sb.R / sa.R - 1.0),
               sb.position_at_material(0.5 * a.initial_radius) - 0.5 * a.initial_radius};
      result.displacement /= sa.position_at_material(0.5 * a.initial_radius) - 0.5 * a.initial_radius;
      return result;
    };
    const auto small = sensitivity(0.005, PlaneModel::plane_stress);
    const auto large = sensitivity(0.01, PlaneModel::plane_stress);
    const double stress_order = std::log2(large.stress / small.stress);
    EXPECT_GT(stress_order, 0.9);
    EXPECT_LT(stress_order, 1.1);
    // R: nu enters at second order, relative O((alpha t)^2) / O(alpha t).
    const double radius_order = std::log2(large.radius / small.radius);
    EXPECT_GT(radius_order, 1.9);
    EXPECT_LT(radius_order, 2.1);
    // The displacement at X = R0/2 depends on nu at first order:
    // u(nu = 0.4)/u(nu = 0) = (1.5 - 0.2)/1.5 from the closed form, to O(alpha t).
    EXPECT_NEAR(small.displacement, 1.3 / 1.5, 0.01);
    // Plane strain: stress ratio 1/(1 - 0.16) at first order, to O(alpha t)
    // (0.005 * 10 margin for the unknown O(1) coefficient, measured ~0.05).
    const auto strain = sensitivity(0.005, PlaneModel::plane_strain);
    EXPECT_NEAR(1.0 + strain.stress, 1.0 / 0.84, 0.005);
  }
} // namespace swellcheck::continuum
