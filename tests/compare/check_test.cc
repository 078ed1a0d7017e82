#include "compare/check.h"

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
  }

  TEST(Check, NegativeToleranceIsRefused)
  {
    EXPECT_THROW(make_check("t", 1.0, 1.0, -1.0, ToleranceKind::absolute, ""),
                 std::invalid_argument);
  }
} // namespace swellcheck::compare
