// The ensemble's size trend (studies/study_runs.h): a least-squares line
// against log10 N over the members, its slope's interval, and where it would
// reach the paper's value.
#include "studies/study_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swellcheck::studies
{
  TEST(SizeTrend, AnExactLogarithmicTrendIsFoundWithTheSizeItReachesTheTargetAt)
  {
    // y = 1 + 0.5 log10 N, two samples per size scattered by +-0.01.
    std::vector<double> sizes, values;
    for (const double n : {300.0, 1133.0, 4000.0, 20000.0})
      for (const double scatter : {-0.01, 0.01})
        {
          sizes.push_back(n);
          values.push_back(1.0 + 0.5 * std::log10(n) + scatter);
        }
    const SizeTrend t = size_trend(sizes, values, 4.3);
    EXPECT_EQ(t.points, 8u);
    EXPECT_NEAR(t.per_decade, 0.5, 1e-12);
    EXPECT_NEAR(t.intercept, 1.0, 1e-12);
    EXPECT_LT(t.per_decade_low, 0.5);
    EXPECT_GT(t.per_decade_high, 0.5);
    EXPECT_NEAR(std::log10(t.size_at_target), 3.3 / 0.5, 1e-9); // 4.3 = 1 + 0.5 log10 N
    // The slope's 95% half-width by the textbook formula: Student's t at 6
    // degrees of freedom (2.446912, tables) times sqrt(s^2 / Sxx), s^2 the
    // residuals' sum of squares (8 of 1e-4) over n - 2.
    double mean_x = 0.0, sxx = 0.0;
    for (const double n : sizes)
      mean_x += std::log10(n) / double(sizes.size());
    for (const double n : sizes)
      sxx += (std::log10(n) - mean_x) * (std::log10(n) - mean_x);
    const double half = 2.446912 * std::sqrt(8e-4 / 6.0 / sxx);
    EXPECT_NEAR(0.5 * (t.per_decade_high - t.per_decade_low), half, 1e-6 * half);
  }

  TEST(SizeTrend, ScatterWithoutATrendGivesNoSizeAndTooFewPointsNoFit)
  {
    // Values that alternate around 2.7 whatever the size: the slope's
    // interval holds 0, so no size is extrapolated.
    const std::vector<double> sizes = {300, 300, 1133, 1133, 4000, 4000};
    const std::vector<double> values = {2.5, 2.9, 2.9, 2.5, 2.5, 2.9};
    const SizeTrend flat = size_trend(sizes, values, 4.3);
    EXPECT_LT(flat.per_decade_low, 0.0);
    EXPECT_GT(flat.per_decade_high, 0.0);
    EXPECT_TRUE(std::isnan(flat.size_at_target));
    // One size, or non-finite values left out below three: no fit.
    EXPECT_TRUE(std::isnan(size_trend({300, 300, 300}, {2.5, 2.6, 2.7}, 4.3).per_decade));
    const SizeTrend few = size_trend({300, 1133, 4000}, {2.5, NAN, 3.0}, 4.3);
    EXPECT_EQ(few.points, 2u);
    EXPECT_TRUE(std::isnan(few.per_decade));
  }
} // namespace swellcheck::studies
