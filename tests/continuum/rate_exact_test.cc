// The rate-exact reference (Chebyshev collocation in X + GSL rk8pd): its own
// convergence, its first-order limit, equilibrium, and its stop at the
// finite-time blow-up of swelling.
#include "continuum/paper_solution.h"
#include "continuum/rate_exact_solution.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swellcheck::continuum
{
  namespace
  {
    Parameters at_alpha_t(const double alpha_t, const double alpha = 1e-5)
    {
      Parameters parameters;
      parameters.swelling_rate = alpha;
      parameters.end_time      = std::abs(alpha_t / alpha);
      return parameters;
    }

    RateExactSnapshot final_snapshot(const Parameters &p)
    {
      return solve_rate_exact(p, {p.end_time}).snapshots.back();
    }

    /// max over r/R of |sigma_rr - first order| / max |first order|.
    double first_order_deviation(const Parameters &p)
    {
      const auto snapshot = final_snapshot(p);
      double     deviation = 0.0, scale = 0.0;
      for (int j = 0; j <= 20; ++j)
        {
          const double rho = j / 20.0;
          const auto   exact = snapshot.stress_at_r_over_R(rho);
          const auto   linear = first_order_stress(p, p.end_time, rho);
          deviation = std::max({deviation, std::abs(exact.sigma_rr - linear.sigma_rr),
                                std::abs(exact.sigma_tt - linear.sigma_tt)});
          scale = std::max(scale, std::abs(linear.sigma_rr));
        }
      return deviation / scale;
    }
  } // namespace

  TEST(RateExactReference, SpectralConvergenceInCollocationPoints)
  {
    // At alpha t = 0.5 (strongly nonlinear), 16 and 32 Chebyshev intervals
    // agree to 1e-10 relative. The FE tests measure errors >= 1e-8 against
    // this reference, so it must be at least 100 times more accurate.
    Parameters coarse = at_alpha_t(0.5), fine = at_alpha_t(0.5);
    coarse.collocation_points = 16;
    fine.collocation_points   = 32;
    const auto a = final_snapshot(coarse), b = final_snapshot(fine);
    const double scale = std::abs(b.sigma_rr.front());
    for (const double X : {0.0, 0.13, 0.5, 0.77, 1.0})
      {
        const double at = X * coarse.initial_radius;
        EXPECT_NEAR(a.stress_at_material(at).sigma_rr, b.stress_at_material(at).sigma_rr, 1e-10 * scale);
        EXPECT_NEAR(a.stress_at_material(at).sigma_tt, b.stress_at_material(at).sigma_tt, 1e-10 * scale);
        EXPECT_NEAR(a.position_at_material(at), b.position_at_material(at), 1e-10 * b.R);
      }
    // Fewer points are visibly worse: the comparison can fail.
    Parameters crude = at_alpha_t(0.5);
    crude.collocation_points = 6;
    EXPECT_GT(std::abs(final_snapshot(crude).sigma_rr.front() - b.sigma_rr.front()), 1e-8 * scale);
  }

  TEST(RateExactReference, TendsToTheFirstOrderClosedFormAtFirstOrder)
  {
    // The relative deviation from the first-order closed form must be
    // O(alpha t): halving alpha t halves it (observed order 1 in [0.9, 1.1]).
    for (const auto plane : {PlaneModel::plane_stress, PlaneModel::plane_strain})
      {
        Parameters small = at_alpha_t(0.005), large = at_alpha_t(0.01);
        small.plane = large.plane = plane;
        const double order = std::log2(first_order_deviation(large) / first_order_deviation(small));
        EXPECT_GT(order, 0.9) << to_string(plane);
        EXPECT_LT(order, 1.1) << to_string(plane);
      }
  }

  TEST(RateExactReference, PaperRadiusIsExactOnlyAtFirstOrder)
  {
    // (R - R_paper)/R0 = O((alpha t)^2): observed order in [1.9, 2.1]; it is
    // not zero (the comparison can fail).
    for (const double alpha : {1e-5, -1e-5})
      {
        const auto difference = [&](const double alpha_t) {
          const Parameters p = at_alpha_t(alpha_t, alpha);
          return std::abs(final_snapshot(p).R - paper_radius(p, p.end_time)) / p.initial_radius;
        };
        const double order = std::log2(difference(0.02) / difference(0.01));
        EXPECT_GT(order, 1.9) << "alpha " << alpha;
        EXPECT_LT(order, 2.1) << "alpha " << alpha;
        EXPECT_GT(difference(0.01), 1e-7);
      }
  }

  TEST(RateExactReference, TractionFreeSelfEquilibratedDisk)
  {
    // Equilibrium (r sigma_rr)' = sigma_tt with sigma_rr(R) = 0 implies
    // int_0^R sigma_tt dr = 0 and int_0^R (sigma_rr + sigma_tt) r dr = 0.
    // Simpson on 400 panels in r of the spectral interpolant: error ~1e-10
    // of the stress scale times R; asserted at 1e-8.
    for (const double alpha : {1e-5, -1e-5})
      {
        const Parameters p = at_alpha_t(0.3, alpha);
        const auto       s = final_snapshot(p);
        const int        n = 400;
        double hoop = 0.0, trace = 0.0, scale = 0.0;
        for (int i = 0; i <= n; ++i)
          {
            const double rho    = double(i) / n;
            const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            const auto   stress = s.stress_at_r_over_R(rho);
            hoop += weight * stress.sigma_tt;
            trace += weight * (stress.sigma_rr + stress.sigma_tt) * rho;
            scale = std::max(scale, std::abs(stress.sigma_rr));
          }
        EXPECT_NEAR(hoop / (3.0 * n), 0.0, 1e-8 * scale);
        EXPECT_NEAR(trace / (3.0 * n), 0.0, 1e-8 * scale);
        EXPECT_NEAR(s.stress_at_r_over_R(1.0).sigma_rr, 0.0, 1e-10 * scale);
        // Centre: sigma_rr = sigma_tt (isotropy at r = 0).
        EXPECT_NEAR(s.sigma_rr.front(), s.sigma_tt.front(), 1e-10 * scale);
      }
  }

  TEST(RateExactReference, StopsWithAClearMessageAtTheBlowUp)
  {
    // Swelling: R(t) of the rate equations blows up before the paper's
    // t* = 3/(2 alpha) (near alpha t = 1.42). Asked for alpha t = 1.49 the
    // integration must stop with an exception naming the time.
    const Parameters p = at_alpha_t(1.49);
    try
      {
        solve_rate_exact(p, {p.end_time});
        FAIL() << "no exception past the blow-up";
      }
    catch (const std::runtime_error &error)
      {
        const std::string message = error.what();
        EXPECT_NE(message.find("blows up"), std::string::npos) << message;
        EXPECT_NE(message.find("at t = "), std::string::npos) << message;
      }
    EXPECT_THROW(solve_rate_exact(p, {2.0, 1.0}), std::invalid_argument);
  }
} // namespace swellcheck::continuum
