// The fit of E recovers a known modulus from noisy synthetic profiles, and
// its 95% interval covers it as often as it claims.
#include "compare/modulus_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swellcheck::compare
{
  namespace
  {
    // Synthetic DEM-like profiles: the rate-exact shape times E, plus noise
    // that is correlated along r within a sector (AR(1), coefficient rho,
    // as neighbouring annuli share force chains) and independent between
    // sectors.
    std::vector<ProfilePoint> synthetic_profiles(const double E, const unsigned sectors,
                                                 const double rho, const double noise,
                                                 std::mt19937 &rng)
    {
      std::normal_distribution<double> gauss(0.0, 1.0);
      std::vector<ProfilePoint>        points;
      const int                        annuli = 8;
      for (unsigned s = 0; s < sectors; ++s)
        for (const double t : {0.25, 0.5, 0.75, 1.0})
          {
            double e_rr = gauss(rng), e_tt = gauss(rng);
            for (int a = 0; a < annuli; ++a)
              {
                const double x = (a + 0.5) / annuli;
                ProfilePoint p;
                p.time     = t;
                p.r_over_R = x;
                p.sector   = s;
                p.model_rr = t / 3.0 * (x - 1.0);
                p.model_tt = t / 3.0 * (2.0 * x - 1.0);
                p.sigma_rr = E * p.model_rr + noise * e_rr;
                p.sigma_tt = E * p.model_tt + noise * e_tt;
                points.push_back(p);
                e_rr = rho * e_rr + std::sqrt(1 - rho * rho) * gauss(rng);
                e_tt = rho * e_tt + std::sqrt(1 - rho * rho) * gauss(rng);
              }
          }
      return points;
    }
  } // namespace

  TEST(ModulusFit, RecoversEWithoutNoiseExactly)
  {
    std::mt19937 rng(1);
    const auto   fit = fit_modulus(synthetic_profiles(0.37, 8, 0.0, 0.0, rng), 8);
    EXPECT_NEAR(fit.E, 0.37, 1e-14);
    EXPECT_NEAR(fit.pooled_E, 0.37, 1e-14);
    EXPECT_NEAR(fit.relative_rms_residual, 0.0, 1e-12);
    EXPECT_EQ(fit.sector_estimates.size(), 8u);
  }

  TEST(ModulusFit, IntervalCoversTheTrueModulusAsClaimed)
  {
    // 200 seeded trials; a 95% interval should cover in 95% of them. The
    // band [0.90, 0.99] is about +-3 binomial standard deviations
    // (sqrt(0.95 * 0.05 / 200) = 0.015) around 0.95.
    const double E = 0.8, rho = 0.7, noise = 0.02;
    int          covered = 0, naive_covered = 0;
    const int    trials = 200;
    for (int trial = 0; trial < trials; ++trial)
      {
        std::mt19937 rng(1000 + trial);
        const auto   fit = fit_modulus(synthetic_profiles(E, 8, rho, noise, rng), 8);
        covered += fit.ci95_low <= E && E <= fit.ci95_high;
        naive_covered += fit.naive_ci95_low <= E && E <= fit.naive_ci95_high;
      }
    const double coverage = static_cast<double>(covered) / trials;
    EXPECT_GE(coverage, 0.90);
    EXPECT_LE(coverage, 0.99);
    // The residual-based interval ignores the correlation between annuli
    // and is too narrow by about sqrt((1 + rho) / (1 - rho)) = 2.4, so it
    // covers only about 60%: the reason for the sector ensemble.
    EXPECT_LT(static_cast<double>(naive_covered) / trials, 0.85);
  }

  TEST(ModulusFit, NeedsTwoSectors)
  {
    std::mt19937 rng(2);
    auto         points = synthetic_profiles(1.0, 1, 0.0, 0.01, rng);
    EXPECT_THROW(fit_modulus(points, 1), std::invalid_argument);
    EXPECT_THROW(fit_modulus(points, 0), std::invalid_argument);
  }
} // namespace swellcheck::compare
