// The agreement checks between two engines' runs (compare/engine_agreement.h):
// each passes on equal runs and fails on the difference it measures, with
// the explanation attached.
#include "compare/engine_agreement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swellcheck::compare
{
  namespace
  {
    EngineRunNumbers a_run()
    {
      EngineRunNumbers n;
      n.engine = "swellcheck";
      n.verdict = "pass";
      n.yield_rule = "zeta";
      n.E = 0.71;
      n.E_independent = 0.73;
      n.strength_ratio = 2.45;
      n.force_ratio = 1.72;
      n.broke = true;
      n.first_break_time = 336.8;
      n.first_break_x = 0.6;
      n.first_break_y = -0.04;
      n.first_break_r_over_R = 0.06;
      n.first_break_i = 1;
      n.first_break_j = 3;
      n.crack_initiation = "center";
      n.crack_advance = 0.85;
      n.breaks = 34;
      for (std::uint64_t b = 0; b < 34; ++b)
        {
          n.broken_bonds.emplace_back(b, b + 1);
          n.bond_forces[{b, b + 1}] = -1e-5 * double(b);
        }
      n.bond_forces_time = 320.0;
      for (int k = 0; k <= 20; ++k)
        {
          const double t = 20.0 * k;
          n.radius_t.push_back(t);
          n.radius.push_back(1.0 + 7e-6 * t);
          n.sigma_t.push_back(t);
          n.sigma_max.push_back(3e-6 * t);
        }
      return n;
    }

    Check named(const std::vector<Check> &checks, const std::string &name)
    {
      const auto found = std::find_if(checks.begin(), checks.end(), [&](const Check &c) { return c.name == name; });
      if (found == checks.end())
        {
          ADD_FAILURE() << "no check " << name;
          return Check{};
        }
      return *found;
    }
  } // namespace

  TEST(EngineAgreement, EqualRunsAgreeOnEveryCheck)
  {
    const auto checks = engine_agreement(a_run(), a_run(), 1.0, 1e-3, 1e-4);
    EXPECT_EQ(checks.size(), 12u);
    for (const auto &c : checks)
      EXPECT_TRUE(c.pass) << c.name << ": " << c.reason;
    EXPECT_TRUE(all_pass(checks));
  }

  TEST(EngineAgreement, EachQuasiStaticDifferenceBeyondItsToleranceFailsWithItsExplanation)
  {
    const EngineRunNumbers s = a_run();
    {
      EngineRunNumbers o = s;
      o.E *= 1.02; // a 2% stiffer law: twice the 1% band
      const auto checks = engine_agreement(s, o, 1.0, 1e-3, 1e-4);
      EXPECT_FALSE(named(checks, "engines.E").pass);
      EXPECT_NE(named(checks, "engines.E").reason.find("why: the laws differ at second order"), std::string::npos);
      EXPECT_FALSE(all_pass(checks));
    }
    {
      EngineRunNumbers o = s;
      for (double &r : o.radius)
        r = 1.0 + 1.02 * (r - 1.0); // 2% of the growth
      EXPECT_NEAR(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.radius_difference_over_growth").value, 0.02, 1e-9);
      EXPECT_FALSE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.radius_difference_over_growth").pass);
    }
    {
      // The neighbouring bond of the same disk, half a diameter away: caught by its ids.
      EngineRunNumbers o = s;
      o.first_break_j = 4;
      o.first_break_x += 0.5;
      EXPECT_FALSE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.first_break_bond").pass);
      o.first_break_i = 3; // the same bond, i and j the other way round
      o.first_break_j = 1;
      EXPECT_TRUE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.first_break_bond").pass);
    }
    {
      // One bond 2% of the largest force off.
      EngineRunNumbers o = s;
      o.bond_forces[{5, 6}] += 0.02 * 33e-5;
      EXPECT_NEAR(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.bond_forces").value, 0.02, 1e-12);
      EXPECT_FALSE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.bond_forces").pass);
      // Forces far below the bonds' strength (here f_n^y = 1e-2) are measured
      // in units of it: 6.6e-6 / 1e-2 passes.
      EXPECT_NEAR(named(engine_agreement(s, o, 1.0, 1e-3, 1e-2), "engines.bond_forces").value, 6.6e-4, 1e-12);
      EXPECT_TRUE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-2), "engines.bond_forces").pass);
    }
    for (const auto &[name, scale] : std::vector<std::pair<std::string, double>>{
           {"engines.sigma_max_difference", 1.02}, {"engines.strength_ratio", 1.02}, {"engines.force_ratio", 1.02}})
      {
        EngineRunNumbers o = s;
        for (double &v : o.sigma_max)
          v *= name == "engines.sigma_max_difference" ? scale : 1.0;
        o.strength_ratio *= name == "engines.strength_ratio" ? scale : 1.0;
        o.force_ratio *= name == "engines.force_ratio" ? scale : 1.0;
        const auto checks = engine_agreement(s, o, 1.0, 1e-3, 1e-4);
        EXPECT_FALSE(named(checks, name).pass) << name;
        // A law whose second-order difference is larger (f_n^y / E_n D_min = 3e-3) allows it.
        EXPECT_TRUE(named(engine_agreement(s, o, 1.0, 3e-3, 1e-4), name).pass) << name;
      }
    {
      EngineRunNumbers o = s;
      o.first_break_time *= 1.015;
      o.yield_rule = "native";
      const Check c = named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.first_break_time");
      EXPECT_FALSE(c.pass);
      EXPECT_NE(c.reason.find("different rules"), std::string::npos) << c.reason;
    }
    {
      EngineRunNumbers o = s;
      o.crack_initiation = "edge";
      EXPECT_FALSE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.crack_initiation_side").pass);
    }
  }

  TEST(EngineAgreement, TheCascadeAfterTheFirstBreakIsAdvisory)
  {
    const EngineRunNumbers s = a_run();
    EngineRunNumbers       o = s;
    o.breaks = 80;
    o.crack_advance = 0.3;
    const auto checks = engine_agreement(s, o, 1.0, 1e-3, 1e-4);
    EXPECT_FALSE(named(checks, "engines.breaks").pass);
    EXPECT_TRUE(named(checks, "engines.breaks").advisory);
    EXPECT_FALSE(named(checks, "engines.crack_advance").pass);
    EXPECT_TRUE(all_pass(checks));
    // The same bonds, the third and fourth swapped: two of 34 in order.
    std::swap(o.broken_bonds[2], o.broken_bonds[3]);
    EXPECT_EQ(breaks_in_the_same_order(s.broken_bonds, o.broken_bonds), 2u);
    EXPECT_NEAR(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.breaks_in_the_same_order").value, 2.0 / 34.0, 1e-15);
    EXPECT_FALSE(named(engine_agreement(s, o, 1.0, 1e-3, 1e-4), "engines.breaks_in_the_same_order").pass);
  }

  TEST(EngineAgreement, ARunWithoutABreakAgainstOneWithFails)
  {
    const EngineRunNumbers s = a_run();
    EngineRunNumbers       o = s;
    o.broke = false;
    const auto checks = engine_agreement(s, o, 1.0, 1e-3, 1e-4);
    const Check c = named(checks, "engines.first_break_time");
    EXPECT_FALSE(c.pass);
    EXPECT_TRUE(c.applicable);
    EXPECT_FALSE(all_pass(checks));
    // Neither broke: the check does not apply, the others still count.
    EngineRunNumbers s2 = s;
    s2.broke = false;
    const auto neither = engine_agreement(s2, o, 1.0, 1e-3, 1e-4);
    EXPECT_FALSE(named(neither, "engines.first_break_time").applicable);
    EXPECT_FALSE(named(neither, "engines.first_break_bond").applicable); // listed, not left out
    EXPECT_TRUE(all_pass(neither));
    EXPECT_FALSE(named(checks, "engines.strength_ratio").pass);
  }

  TEST(EngineAgreement, LargestRelativeDifferenceInterpolatesAndStopsAtTheGivenTime)
  {
    // b = 1.01 a on other times: 0.01 of a's largest value.
    const std::vector<double> a_t = {0, 1, 2, 3, 4}, a = {0, 1, 2, 3, 4};
    const std::vector<double> b_t = {0, 0.5, 1.5, 2.5, 3.5, 4}, b = {0, 0.505, 1.515, 2.525, 3.535, 4.04};
    EXPECT_NEAR(largest_relative_difference(a_t, a, b_t, b, 10.0, 0.0), 0.01, 1e-12);
    // b departs from 1.01 a after t = 2 (b(4) = 5): up to t = 2 only, 0.01;
    // over all, |5 - 4| / 4.
    std::vector<double> late = b;
    late.back() = 5.0;
    EXPECT_NEAR(largest_relative_difference(a_t, a, b_t, late, 2.0, 0.0), 0.01, 1e-12);
    EXPECT_NEAR(largest_relative_difference(a_t, a, b_t, late, 10.0, 0.0), 0.25, 1e-12);
    // Against an offset (R/R0 - 1): a = 1 + t/100, b = 1 + 1.02 t/100.
    std::vector<double> ra, rb;
    for (const double t : a_t)
      {
        ra.push_back(1.0 + t / 100);
        rb.push_back(1.0 + 1.02 * t / 100);
      }
    EXPECT_NEAR(largest_relative_difference(a_t, ra, a_t, rb, 10.0, 1.0), 0.02, 1e-12);
    EXPECT_TRUE(std::isnan(largest_relative_difference(a_t, a, {10, 11}, {1, 1}, 10.0, 0.0)));
  }
} // namespace swellcheck::compare
