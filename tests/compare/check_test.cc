#include "compare/check.h"
#include "compare/reproduction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swellcheck::compare
{
  TEST(Check, ToleranceKindsDecide)
  {
    EXPECT_TRUE(make_check("a", 1.05, 1.0, 0.1, ToleranceKind::absolute, "").pass);
    EXPECT_FALSE(make_check("a", 1.2, 1.0, 0.1, ToleranceKind::absolute, "").pass);
    EXPECT_TRUE(make_check("r", 105., 100., 0.05, ToleranceKind::relative, "").pass);
    EXPECT_FALSE(make_check("r", 106., 100., 0.05, ToleranceKind::relative, "").pass);
    EXPECT_TRUE(make_check("m", 0.5, 1.0, 0.0, ToleranceKind::at_most, "").pass);
    EXPECT_FALSE(make_check("m", 1.5, 1.0, 0.1, ToleranceKind::at_most, "").pass);
    EXPECT_TRUE(make_check("l", 1.5, 1.0, 0.0, ToleranceKind::at_least, "").pass);
    EXPECT_FALSE(make_check("l", 0.5, 1.0, 0.1, ToleranceKind::at_least, "").pass);
  }

  TEST(Check, NonFiniteNeverPasses)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(make_check("n", nan, 1.0, 1e9, ToleranceKind::absolute, "").pass);
    EXPECT_FALSE(make_check("i", inf, 1.0, inf, ToleranceKind::at_most, "").pass);
    EXPECT_FALSE(make_check("r", 1.0, nan, 1.0, ToleranceKind::relative, "").pass);
  }

  TEST(Check, VerdictNeedsEveryCheckAndAtLeastOne)
  {
    EXPECT_FALSE(all_pass({}));
    const auto good = make_check("g", 1.0, 1.0, 0.0, ToleranceKind::absolute, "");
    const auto bad  = make_check("b", 2.0, 1.0, 0.0, ToleranceKind::absolute, "");
    EXPECT_TRUE(all_pass({good, good}));
    EXPECT_FALSE(all_pass({good, bad}));
    // An advisory check is reported but does not decide the verdict; alone
    // it is not a verdict at all.
    auto advisory     = bad;
    advisory.advisory = true;
    EXPECT_FALSE(advisory.pass);
    EXPECT_TRUE(all_pass({good, advisory}));
    EXPECT_FALSE(all_pass({advisory}));
    EXPECT_FALSE(all_pass({bad, advisory}));
  }

  TEST(Reproduction, AClaimIsReproducedOnlyInsideTheRunsOwnInterval)
  {
    EXPECT_TRUE(make_claim("c", 4.3, 4.0, 3.9, 4.4, "", "").reproduced);
    EXPECT_FALSE(make_claim("c", 4.3, 4.0, 3.9, 4.2, "", "").reproduced);
    EXPECT_FALSE(make_claim("c", 4.3, NAN, NAN, NAN, "", "not reached").reproduced);
  }

  TEST(Reproduction, SectorIntervalIsTheStudentTHalfWidthOfTheSectorMean)
  {
    // Sectors 1, 2, 3: mean 2, sd 1, standard error 1/sqrt(3), t(0.975, 2) = 4.303.
    const auto [low, high] = mean_interval(10.0, {1.0, 2.0, 3.0});
    EXPECT_NEAR(high - 10.0, 4.302652729911275 / std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(10.0 - low, high - 10.0, 1e-12);
    EXPECT_TRUE(std::isnan(mean_interval(1.0, {1.0}).first));
  }

  TEST(Reproduction, SectorStatisticsOfAnEvenRingOfDisks)
  {
    // 16 unit disks on a ring of radius 3, each bonded to the next: every
    // sector of 8 holds two disks and two bonds, coordination 2.
    std::vector<Disk>         disks;
    std::vector<ContactForce> bonds;
    for (int k = 0; k < 16; ++k)
      {
        const double a = (k + 0.25) * 2.0 * M_PI / 16.0, b = (k + 0.75) * 2.0 * M_PI / 16.0;
        disks.push_back({3.0 * std::cos(a), 3.0 * std::sin(a), 1.0});
        ContactForce c;
        c.position = {3.0 * std::cos(b), 3.0 * std::sin(b)};
        c.bonded   = true;
        bonds.push_back(c);
      }
    const auto s = sample_statistics_by_sector(disks, bonds, {0.0, 0.0}, 5.0, 8);
    ASSERT_EQ(s.coordination.size(), 8u);
    for (unsigned k = 0; k < 8; ++k)
      {
        EXPECT_NEAR(s.coordination[k], 2.0, 1e-12) << k;
        EXPECT_NEAR(s.solid_fraction[k], 2.0 * M_PI / 4.0 / (M_PI * 25.0 / 8.0), 1e-12) << k;
      }
  }

  TEST(Reproduction, WithoutFailureTheStrengthClaimsAreNotReproducedWithTheReason)
  {
    ReproductionInput in;
    in.solid_fraction = 0.84;
    in.coordination   = 3.74;
    in.sectors.solid_fraction = {0.83, 0.85, 0.84};
    in.sectors.coordination   = {3.7, 3.8, 3.72};
    in.not_reached            = "not reached: no bond broke";
    const auto table = reproduction_table(in);
    ASSERT_EQ(table.size(), 4u);
    EXPECT_FALSE(table[0].reproduced); // 0.89 far outside [0.815, 0.865]
    EXPECT_FALSE(table[2].reproduced);
    EXPECT_EQ(table[2].reason, "not reached: no bond broke");
    EXPECT_EQ(table[3].reason, "not reached: no bond broke");
  }

  TEST(Check, AToleranceOrValueARunCannotGiveIsAFailedCheckWithItsReason)
  {
    // A tolerance derived from a signed fit can come out negative or NaN on
    // a run far from the model: the check fails and says why, it does not
    // throw (that used to stop compare without a verdict).
    for (const double tolerance : {-1.0, double(NAN), double(INFINITY)})
      {
        const Check c = make_check("t", 1.0, 1.0, tolerance, ToleranceKind::absolute, "");
        EXPECT_FALSE(c.pass);
        EXPECT_NE(c.reason.find("tolerance"), std::string::npos) << c.reason;
      }
    const Check nan_value = make_check("t", NAN, 1.0, 1.0, ToleranceKind::absolute, "");
    EXPECT_FALSE(nan_value.pass);
    EXPECT_NE(nan_value.reason.find("value"), std::string::npos);
    EXPECT_TRUE(make_check("t", 1.0, 1.0, 0.0, ToleranceKind::absolute, "").reason.empty());
  }

  TEST(Check, FactorKindAcceptsExactlyTheStatedBand)
  {
    // "A factor 1.5 either way" of 4.3: [2.867, 6.45], no wider.
    EXPECT_TRUE(make_check("t", 4.3 / 1.5 + 1e-9, 4.3, 1.5, ToleranceKind::factor, "").pass);
    EXPECT_FALSE(make_check("t", 2.80, 4.3, 1.5, ToleranceKind::factor, "").pass);
    EXPECT_TRUE(make_check("t", 6.45 - 1e-9, 4.3, 1.5, ToleranceKind::factor, "").pass);
    EXPECT_FALSE(make_check("t", 6.46, 4.3, 1.5, ToleranceKind::factor, "").pass);
    // A factor below 1 is no band.
    EXPECT_FALSE(make_check("t", 4.3, 4.3, 0.9, ToleranceKind::factor, "").pass);
  }

  TEST(Check, NotApplicableAndFailedChecksAreListedNotCounted)
  {
    std::vector<Check> checks = {make_check("a", 1.0, 1.0, 0.1, ToleranceKind::absolute, "")};
    checks.push_back(not_applicable_check("b", "what b measures", "this field breaks no bond"));
    EXPECT_TRUE(all_pass(checks));
    checks.push_back(failed_check("c", "what c measures", "not reached"));
    EXPECT_FALSE(all_pass(checks));
    // Only not-applicable checks: no verdict can pass.
    EXPECT_FALSE(all_pass({not_applicable_check("b", "", "none")}));
  }
} // namespace swellcheck::compare
