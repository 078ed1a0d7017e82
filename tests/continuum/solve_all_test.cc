// The entry point: rows for the three models, findings, statistics.
#include "continuum/paper_solution.h"
#include "continuum/solve_all.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace swellcheck::continuum
{
  namespace
  {
    const Finding &find(const Results &results, const std::string &name)
    {
      for (const auto &finding : results.findings)
        if (finding.name == name)
          return finding;
      throw std::runtime_error("no finding " + name);
    }
  } // namespace

  TEST(SolveAll, RowsForEveryModelTimeAndRadius)
  {
    Parameters p; // the paper's scale: alpha t = 0.002 at the end
    p.swelling_rate  = 1e-5;
    p.end_time       = 200.0;
    p.element_degree = 3; // P3 on 16 cells: the accuracy the benchmark targets
    const auto results = solve_all(p);
    EXPECT_EQ(results.profiles.size(), 3u * p.output_times * p.profile_points);
    EXPECT_EQ(results.radius.size(), 3u * (p.output_times + 1));
    std::set<std::string> models;
    for (const auto &row : results.profiles)
      {
        models.insert(row.model);
        EXPECT_GT(row.t, 0.0);
        EXPECT_LE(row.t, p.end_time);
        EXPECT_GE(row.r_over_R, 0.0);
        EXPECT_LE(row.r_over_R, 1.0);
        EXPECT_TRUE(std::isfinite(row.sigma_rr) && std::isfinite(row.sigma_tt));
      }
    EXPECT_EQ(models, (std::set<std::string>{"paper", "rate-exact", "fe"}));

    // The fe model reproduces rate-exact with P3 / 16 cells / rtol 1e-10
    // to 1e-8 (the benchmark's target accuracy; P2 on 16 cells gives ~2e-6
    // here, the spatial error of the O(alpha t) non-polynomial part).
    EXPECT_LT(find(results, "fe sigma_rr max relative error against rate-exact at end time").value, 1e-8);
    // The fe profile rows (Lagrange interpolation of the quadrature values
    // of the containing cell, extrapolated to r/R = 0 and 1) match the
    // rate-exact rows to the same 1e-8 of the stress scale.
    double scale = 0.0;
    for (const auto &row : results.profiles)
      scale = std::max(scale, std::abs(row.sigma_rr));
    for (std::size_t k = 0; k + 2 < results.profiles.size(); k += 3)
      {
        const auto &exact = results.profiles[k + 1], &fe = results.profiles[k + 2];
        ASSERT_EQ(exact.model, "rate-exact");
        ASSERT_EQ(fe.model, "fe");
        ASSERT_EQ(exact.r_over_R, fe.r_over_R);
        EXPECT_NEAR(fe.sigma_rr, exact.sigma_rr, 1e-8 * scale) << "t " << fe.t << " r/R " << fe.r_over_R;
        EXPECT_NEAR(fe.sigma_tt, exact.sigma_tt, 1e-8 * scale) << "t " << fe.t << " r/R " << fe.r_over_R;
      }
    // Paper over rate-exact amplitude: 2 at first order, off by O(alpha t)
    // (0.002 here; the finite-alpha t correction coefficient is ~0.4).
    EXPECT_EQ(find(results, "stress amplitude ratio paper / rate-exact, first order").value, 2.0);
    EXPECT_NEAR(find(results, "stress amplitude ratio paper / rate-exact at alpha t = 0.002").value,
                2.0, 0.002);
    // Statistics: reference, main fe run and the nine-setting sweep.
    EXPECT_EQ(results.statistics.size(), 11u);
    for (const auto &statistics : results.statistics)
      {
        EXPECT_GT(statistics.steps, 0);
        EXPECT_GT(statistics.rhs_evaluations, 0);
        // ARKode and the reference solve one velocity problem per RHS
        // evaluation (more with difference-quotient Jacobian products); IDA
        // counts solves with its dense Jacobian, far fewer than residuals.
        const bool ida = statistics.setting.rfind("ida", 0) == 0;
        EXPECT_GE(statistics.linear_solves, ida ? 1 : statistics.rhs_evaluations) << statistics.setting;
        EXPECT_GE(statistics.wall_seconds, 0.0);
      }
  }

  TEST(SolveAll, ShrinkageWorksTheSameWay)
  {
    Parameters p;
    p.swelling_rate = -1e-5;
    p.end_time      = 3e4; // alpha t = -0.3
    p.cost_study    = false;
    const auto results = solve_all(p);
    for (const auto &row : results.radius)
      {
        if (row.t > 0.0)
          {
            EXPECT_LT(row.R, p.initial_radius) << row.model;
          }
      }
    // Largest tension: hoop stress at the edge, negative (compression positive).
    for (const auto &row : results.profiles)
      {
        if (row.r_over_R == 1.0)
          {
            EXPECT_LT(row.sigma_tt, 0.0) << row.model;
          }
      }
  }

  TEST(SolveAll, PlaneStrainAmplitudeRatio)
  {
    // Plane strain: Eq. 8 over rate-exact is 2 (1 - nu^2) at first order;
    // at alpha t = 0.002 it is off by O(alpha t) (coefficient ~0.4, see the
    // plane-stress case), asserted within alpha t.
    Parameters p; // alpha t = 0.002 at the end
    p.swelling_rate = 1e-5;
    p.end_time      = 200.0;
    p.plane         = PlaneModel::plane_strain;
    p.cost_study = false;
    const auto   results = solve_all(p);
    const double nu      = p.poisson_ratio;
    EXPECT_DOUBLE_EQ(find(results, "stress amplitude ratio paper / rate-exact, first order").value,
                     2.0 * (1.0 - nu * nu));
    EXPECT_NEAR(find(results, "stress amplitude ratio paper / rate-exact at alpha t = 0.002").value,
                2.0 * (1.0 - nu * nu), 0.002);
  }
} // namespace swellcheck::continuum
