// Crack initiation and front, contact statistics and the theoretical
// strength, on hand-made data whose answers are known.
#include "compare/failure_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::compare
{
  namespace
  {
    BreakEvent at(const double t, const double r_over_R)
    {
      BreakEvent b;
      b.time     = t;
      b.r_over_R = r_over_R;
      return b;
    }
  } // namespace

  TEST(FailureAnalysis, InitiationIsTheEarliestBreakWhateverTheOrder)
  {
    const auto centre = crack_initiation({at(5.0, 0.4), at(3.0, 0.05), at(4.0, 0.9)});
    EXPECT_EQ(centre.time, 3.0);
    EXPECT_EQ(centre.r_over_R, 0.05);
    EXPECT_EQ(centre.place, "center");
    EXPECT_EQ(crack_initiation({at(2.0, 0.97), at(3.0, 0.1)}).place, "edge");
    EXPECT_THROW(crack_initiation({}), std::invalid_argument);
  }

  TEST(FailureAnalysis, TheoreticalStrengthIsContactDensityTimesBranchTimesYield)
  {
    // Four bonded contacts in the disk of radius 2 (area 4 pi), branch
    // lengths 1, 1, 2, 2; tensile forces 1 and 3; one unbonded contact
    // and one outside that do not count.
    std::vector<ContactForce> contacts(6);
    const double lengths[] = {1.0, 1.0, 2.0, 2.0, 1.0, 1.0};
    const double forces[]  = {-1.0, -3.0, 0.5, 0.0, -10.0, -10.0};
    for (int i = 0; i < 6; ++i)
      {
        contacts[i].position     = {i < 5 ? 0.3 * i : 5.0, 0.0};
        contacts[i].lx           = lengths[i];
        contacts[i].normal_force = forces[i];
        contacts[i].bonded       = i != 4;
      }
    const auto stats = contact_statistics(contacts, {0.0, 0.0}, 0.0, 2.0);
    EXPECT_EQ(stats.contacts, 4u);
    EXPECT_NEAR(stats.contacts_per_area, 4.0 / (4.0 * M_PI), 1e-15);
    EXPECT_NEAR(stats.mean_branch_length, 1.5, 1e-15);

    // The failure zone about the origin holds the bonded tensile forces 1
    // and 3 (mean 2); the strongest of the snapshot is the bond at x = 5
    // (10), outside the zone; the unbonded -10 counts nowhere.
    const auto zone = failure_zone(contacts, {0.0, 0.0}, 2.0);
    EXPECT_EQ(zone.tensile_forces.size(), 2u);
    EXPECT_DOUBLE_EQ(zone.mean(), 2.0);
    EXPECT_DOUBLE_EQ(zone.strongest, 10.0);
    EXPECT_TRUE(std::isnan(failure_zone(contacts, {-50.0, 0.0}, 1.0).mean()));
    EXPECT_THROW(failure_zone(contacts, {0.0, 0.0}, 0.0), std::invalid_argument);

    const auto strength = tensile_strength(0.01, stats, 3.0, zone, {3.0, 2.0});
    EXPECT_NEAR(strength.sigma_th, 1.0 / M_PI * 1.5 * 3.0, 1e-14);
    EXPECT_NEAR(strength.ratio, strength.sigma_th / 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(strength.force_ratio, 5.0);
    EXPECT_DOUBLE_EQ(strength.force_ratio_sample, 1.5);
  }

  TEST(FailureAnalysis, LineFitRecoversSlopeAndLinearity)
  {
    std::vector<double> t, y, curved;
    for (int i = 0; i <= 10; ++i)
      {
        t.push_back(i);
        y.push_back(0.5 + 2.0 * i);
        curved.push_back(i * i * i);
      }
    const auto line = fit_line(t, y);
    EXPECT_NEAR(line.slope, 2.0, 1e-13);
    EXPECT_NEAR(line.intercept, 0.5, 1e-12);
    EXPECT_NEAR(line.r_squared, 1.0, 1e-14);
    EXPECT_LT(fit_line(t, curved).r_squared, 0.9); // a cubic is not a line
    EXPECT_THROW(fit_line({1.0, 2.0}, {1.0, 2.0}), std::invalid_argument);
    // Constant data say nothing of linearity: no R^2 (it was 1, which passed
    // the linearity check).
    EXPECT_TRUE(std::isnan(fit_line(t, std::vector<double>(t.size(), 3.0)).r_squared));
  }
} // namespace swellcheck::compare
