// The advancing-front packing (dem/front_packing.h): no two disks overlap,
// every disk after the first three rests on two disks placed before it, the
// packing is dense and disordered, and the same diameters give the same
// centres; and a sample prepared from it has the statistics of one
// prepared from the random placement.
#include "dem/front_packing.h"
#include "dem/sample_preparation.h"

#include <gtest/gtest.h>

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace swellcheck::dem
{
  namespace
  {
    std::vector<double> uniform_diameters(const std::size_t n, const double ratio, const unsigned long seed)
    {
      std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
      gsl_rng_set(rng.get(), seed);
      std::vector<double> d(n);
      for (double &D : d)
        D = 1.0 + (ratio - 1.0) * gsl_rng_uniform(rng.get());
      return d;
    }

    // Gap between disks a and b over the sum of their radii.
    double relative_gap(const FrontPacking &p, const std::vector<double> &d, const std::size_t a,
                        const std::size_t b)
    {
      const double s = 0.5 * (d[a] + d[b]);
      return (std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]) - s) / s;
    }
  } // namespace

  TEST(FrontPacking, NoOverlapAndEveryDiskRestsOnTwoEarlierOnes)
  {
    const std::vector<double> d = uniform_diameters(3000, 1.2, 3);
    const FrontPacking        p = advancing_front_packing(d);
    ASSERT_EQ(p.x.size(), d.size());
    double worst_overlap = 0.0;
    std::size_t fewer_than_two = 0;
    for (std::size_t k = 0; k < d.size(); ++k)
      {
        unsigned supports = 0;
        for (std::size_t j = 0; j < d.size(); ++j)
          {
            if (j == k)
              continue;
            const double gap = relative_gap(p, d, k, j);
            worst_overlap    = std::max(worst_overlap, -gap);
            supports += j < k && std::abs(gap) < 1e-9;
          }
        fewer_than_two += k >= 3 && supports < 2;
      }
    EXPECT_LT(worst_overlap, 1e-9);
    EXPECT_EQ(fewer_than_two, 0u);
  }

  TEST(FrontPacking, DenseDisorderedAndRound)
  {
    const std::vector<double> d = uniform_diameters(4000, 1.2, 5);
    const FrontPacking        p = advancing_front_packing(d);
    // Area fraction inside a circle well inside the packing (disks whose
    // centre is inside counted whole: the edge error is of order D / R).
    double r_max = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k)
      r_max = std::max(r_max, std::hypot(p.x[k], p.y[k]));
    const double R = 0.7 * r_max;
    double       area = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k)
      if (std::hypot(p.x[k], p.y[k]) < R)
        area += 0.25 * M_PI * d[k] * d[k];
    const double fraction = area / (M_PI * R * R);
    // Measured 0.82-0.83 (prototype, three seeds); a crystal of these
    // disks would be near 0.9, a random loose packing below 0.8.
    EXPECT_GT(fraction, 0.80);
    EXPECT_LT(fraction, 0.86);
    // Round: the packing's extent in x and y agree to a few diameters.
    const auto [xmin, xmax] = std::minmax_element(p.x.begin(), p.x.end());
    const auto [ymin, ymax] = std::minmax_element(p.y.begin(), p.y.end());
    EXPECT_NEAR(*xmax - *xmin, *ymax - *ymin, 6.0);
  }

  TEST(FrontPacking, TheSameDiametersGiveTheSameCentres)
  {
    const std::vector<double> d = uniform_diameters(500, 1.5, 7);
    const FrontPacking        a = advancing_front_packing(d), b = advancing_front_packing(d);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }

  TEST(FrontPacking, RefusesTooFewOrBadDiameters)
  {
    EXPECT_THROW(advancing_front_packing({1.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(advancing_front_packing({1.0, 1.0, -1.0}), std::invalid_argument);
    EXPECT_THROW(advancing_front_packing({1.0, NAN, 1.0}), std::invalid_argument);
  }

  TEST(FrontPacking, ASampleFromItHasTheStatisticsOfTheRandomPlacement)
  {
    // The compaction, not the placement, sets the jammed state. Measured on
    // the paper's 1133 disks (SamplePreparation/1133/0 and /1133/1): solid
    // fraction 0.8369 / 0.8391, coordination 3.740 / 3.762; at 4000 disks
    // 0.8372 / 0.8378 and 3.770 / 3.761. Held to 0.01 and 0.05: a start
    // that stayed as placed (0.824, coordination 4.00) fails both. (600
    // disks were too few: 0.0097 and 0.08 apart, seed scatter.)
    SampleParameters random;
    random.particles       = 1133;
    SampleParameters front = random;
    front.placement        = Placement::front;
    const SampleStatistics a = SamplePreparation(random, ContactParameters{}).run().statistics;
    const SampleStatistics b = SamplePreparation(front, ContactParameters{}).run().statistics;
    EXPECT_NEAR(a.solid_fraction, b.solid_fraction, 0.01);
    EXPECT_NEAR(a.coordination_without_rattlers, b.coordination_without_rattlers, 0.05);
  }
} // namespace swellcheck::dem
