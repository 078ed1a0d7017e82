#include "compare/check.h"
#include "compare/sample_checks.h"

#include <gtest/gtest.h>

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

  TEST(SampleChecks, CoordinationIsCountedSolidFractionIsAdvisory)
  {
    // The paper's own numbers pass both.
    auto paper = sample_checks(paper::solid_fraction, paper::coordination);
    ASSERT_EQ(paper.size(), 2u);
    EXPECT_TRUE(paper[0].pass && paper[1].pass);
    EXPECT_FALSE(paper[0].advisory);
    EXPECT_TRUE(paper[1].advisory);
    // The embedded sample's values (0.837, 3.735): coordination within 0.2,
    // solid fraction outside 0.02 and flagged, the verdict not failed by it.
    const auto ours = sample_checks(0.837, 3.735);
    EXPECT_TRUE(ours[0].pass);
    EXPECT_FALSE(ours[1].pass);
    EXPECT_TRUE(all_pass(ours));
    // A coordination of 3.5 fails.
    EXPECT_FALSE(sample_checks(0.89, 3.5)[0].pass);
  }

  TEST(Check, NegativeToleranceIsRefused)
  {
    EXPECT_THROW(make_check("t", 1.0, 1.0, -1.0, ToleranceKind::absolute, ""),
                 std::invalid_argument);
  }
} // namespace swellcheck::compare
