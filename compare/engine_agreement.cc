#include "compare/engine_agreement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swellcheck::compare
{
  namespace
  {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();

    /// b at time t by linear interpolation; NaN outside b's times.
    double interpolate(const std::vector<double> &t, const std::vector<double> &v, const double at)
    {
      if (t.empty() || at < t.front() || at > t.back())
        return nan;
      const auto upper = std::lower_bound(t.begin(), t.end(), at);
      const std::size_t k = std::size_t(upper - t.begin());
      if (t[k] == at || k == 0)
        return v[k];
      const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
      return v[k - 1] + w * (v[k] - v[k - 1]);
    }

    Check with_explanation(Check check, const std::string &explanation)
    {
      if (!check.pass && check.applicable)
        check.reason = (check.reason.empty() ? "" : check.reason + "; ") + "why: " + explanation;
      return check;
    }
  } // namespace

  double largest_relative_difference(const std::vector<double> &a_t, const std::vector<double> &a,
                                     const std::vector<double> &b_t, const std::vector<double> &b,
                                     const double until, const double offset)
  {
    double largest_difference = 0.0, scale = 0.0;
    bool   common = false;
    for (std::size_t k = 0; k < a_t.size() && k < a.size(); ++k)
      {
        if (a_t[k] > until)
          break;
        const double other = interpolate(b_t, b, a_t[k]);
        if (!std::isfinite(other))
          continue;
        common = true;
        largest_difference = std::max(largest_difference, std::abs(other - a[k]));
        scale = std::max(scale, std::abs(a[k] - offset));
      }
    return common && scale > 0.0 ? largest_difference / scale : nan;
  }

  std::size_t breaks_in_the_same_order(const std::vector<std::pair<std::uint64_t, std::uint64_t>> &a,
                                       const std::vector<std::pair<std::uint64_t, std::uint64_t>> &b)
  {
    std::size_t same = 0;
    while (same < a.size() && same < b.size() && a[same] == b[same])
      ++same;
    return same;
  }

  std::vector<Check> engine_agreement(const EngineRunNumbers &s, const EngineRunNumbers &o,
                                      const double minimum_diameter, const double law_order,
                                      const double normal_yield_force)
  {
    // The two laws are the same linear bond law at first order in the
    // displacements; they differ at second order (exact edge-point springs
    // and the geometric term of a turning normal against YADE's incremental
    // springs), by at most the largest elastic strain of a bond,
    // law_order = f_n^y / (E_n D_min) (1e-3 for the paper's law). The
    // quasi-static quantities are held to ten times that.
    const double quasistatic = 10.0 * law_order;
    const std::string laws =
      "the laws differ at second order in the bond displacements (about " + reason_number(law_order) +
      " of the force at yield: "
      "YADE's incremental shear and rolling springs against swellcheck's body-fixed edge points and "
      "the geometric term), and in the damping (YADE's velocities half a step behind); a larger "
      "difference means the run is not quasi-static (alpha R0/c too large: see `swellcheck study "
      "stability`) or one engine's law is not the scene's";
    const bool same_rule = s.yield_rule == o.yield_rule;
    const std::string yield =
      same_rule ? laws
                : "the engines break bonds by different rules (" + s.engine + ": " + s.yield_rule + ", " + o.engine +
                    ": " + o.yield_rule + "; YADE's native rule breaks in tension at -f_n = f_n^y and in "
                                          "shear by Mohr-Coulomb, with no combined or moment term, so later)";
    std::vector<Check> checks;
    // A quantity neither run has (a scene without a fit, a profile or a
    // crack: the uniform and single-particle fields) is listed as not
    // applicable; one that only one run has fails (its value is NaN).
    const auto unless_neither = [&](Check check, const bool neither, const std::string &why) {
      return neither ? not_applicable_check(check.name, check.note, why) : with_explanation(check, laws);
    };
    const std::string no_fit = "neither run has it (the scene's comparison makes no fit, profile or crack)";
    checks.push_back(unless_neither(
      make_check("engines.E", o.E, s.E, quasistatic, ToleranceKind::relative,
                 "E fitted to the other engine's profiles against swellcheck's on the same sample and "
                 "snapshot times; ten times the laws' second-order difference"),
      !std::isfinite(s.E) && !std::isfinite(o.E), no_fit));
    const double until = std::min(s.broke ? s.first_break_time : std::numeric_limits<double>::infinity(),
                                  o.broke ? o.first_break_time : std::numeric_limits<double>::infinity());
    double growth = 0.0;
    for (std::size_t k = 0; k < s.radius_t.size() && k < s.radius.size() && s.radius_t[k] <= until; ++k)
      growth = std::max(growth, std::abs(s.radius[k] - 1.0));
    checks.push_back(unless_neither(
      make_check("engines.radius_difference_over_growth",
                 largest_relative_difference(s.radius_t, s.radius, o.radius_t, o.radius, until, 1.0), 0.0,
                 quasistatic, ToleranceKind::at_most,
                 "largest |R_other(t) - R(t)| before the first break, over the largest growth R(t) - R0 "
                 "there; ten times the laws' second-order difference"),
      growth < 1e-6, "R(t) grows by less than 1e-6 R0 in swellcheck's run: no growth to compare"));
    checks.push_back(unless_neither(
      make_check("engines.sigma_max_difference",
                 largest_relative_difference(s.sigma_t, s.sigma_max, o.sigma_t, o.sigma_max, until, 0.0), 0.0,
                 quasistatic, ToleranceKind::at_most,
                 "largest |sigma_max,other(t) - sigma_max(t)| of the coarse-grained stress before the "
                 "first break, over the largest sigma_max there; ten times the laws' difference"),
      s.sigma_max.empty() && o.sigma_max.empty(), no_fit));
    // Bond for bond: every scene has bonds, so this check applies to the
    // fields without a fit too (single-particle, uniform).
    {
      double largest_force = 0.0, largest_difference = 0.0;
      std::size_t common = 0;
      for (const auto &[bond, force] : s.bond_forces)
        {
          const auto other = o.bond_forces.find(bond);
          if (other == o.bond_forces.end())
            continue;
          ++common;
          largest_force = std::max(largest_force, std::abs(force));
          largest_difference = std::max(largest_difference, std::abs(other->second - force));
        }
      // Over the largest force, or the bonds' strength where the forces stay
      // below it: forces far below f_n^y (the homothety's dynamic lag) are
      // the start-up's ringing, whose phase the damping sets, not a
      // quasi-static response of the law.
      const double scale = std::max(largest_force, normal_yield_force);
      Check forces = make_check(
        "engines.bond_forces", scale > 0.0 ? largest_difference / scale : nan, 0.0, quasistatic,
        ToleranceKind::at_most,
        "largest |f_n,other - f_n| over the bonds of one snapshot (t = " + reason_number(s.bond_forces_time) +
          ", the last before the first break), over the largest |f_n| there or f_n^y if that is larger; " +
          std::to_string(common) + " of " + std::to_string(s.bond_forces.size()) +
          " bonds in both; ten times the laws' second-order difference");
      if (s.bond_forces.empty() && o.bond_forces.empty())
        checks.push_back(not_applicable_check(forces.name, forces.note, "no snapshot at one time in both runs"));
      else
        checks.push_back(with_explanation(forces, laws));
    }
    if (!s.broke || !o.broke)
      {
        // Listed, never left out: failed when one engine broke a bond and
        // the other did not, not applicable when neither did.
        const std::string which = !s.broke && !o.broke ? "neither engine broke a bond"
                                  : !s.broke           ? s.engine + " broke no bond"
                                                       : o.engine + " broke no bond";
        for (const auto &[name, note] :
             std::vector<std::pair<std::string, std::string>>{
               {"engines.first_break_time", "the first break's time"},
               {"engines.first_break_bond", "the first break's bond"},
               {"engines.strength_ratio", "sigma_th / sigma_y at crack initiation"},
               {"engines.force_ratio", "strongest over mean tensile force at initiation"},
               {"engines.crack_initiation_side", "the crack's starting side"}})
          checks.push_back(s.broke != o.broke ? failed_check(name, note, which)
                                              : not_applicable_check(name, note, which));
        return checks;
      }
    // The load grows linearly in time, so a relative force difference is
    // the same relative time difference (one step, which detects the break,
    // is about 2e-4 of the paper scenes' first-break time).
    checks.push_back(with_explanation(
      make_check("engines.first_break_time", o.first_break_time, s.first_break_time, quasistatic,
                 ToleranceKind::relative,
                 "the first bond breaks at the same time: the load grows linearly, so ten times the laws' "
                 "relative force difference"),
      yield));
    const bool same_bond = std::minmax(o.first_break_i, o.first_break_j) == std::minmax(s.first_break_i, s.first_break_j);
    checks.push_back(with_explanation(
      make_check("engines.first_break_bond", same_bond ? 1.0 : 0.0, 1.0, 0.0, ToleranceKind::absolute,
                 "the first bond to break is the same (particle ids " + std::to_string(s.first_break_i) + "-" +
                   std::to_string(s.first_break_j) + " and " + std::to_string(o.first_break_i) + "-" +
                   std::to_string(o.first_break_j) + "; its contact points " +
                   reason_number(std::hypot(o.first_break_x - s.first_break_x, o.first_break_y - s.first_break_y) /
                                 minimum_diameter) +
                   " D_min apart)"),
      yield));
    const auto yield_unless_neither = [&](Check check, const bool neither) {
      return neither ? not_applicable_check(check.name, check.note, no_fit) : with_explanation(check, yield);
    };
    checks.push_back(yield_unless_neither(
      make_check("engines.strength_ratio", o.strength_ratio, s.strength_ratio, quasistatic,
                 ToleranceKind::relative,
                 "sigma_th / sigma_y at crack initiation; ten times the laws' difference"),
      !std::isfinite(s.strength_ratio) && !std::isfinite(o.strength_ratio)));
    checks.push_back(yield_unless_neither(
      make_check("engines.force_ratio", o.force_ratio, s.force_ratio, quasistatic, ToleranceKind::relative,
                 "strongest over mean tensile force of the failure zone at initiation; ten times the "
                 "laws' difference"),
      !std::isfinite(s.force_ratio) && !std::isfinite(o.force_ratio)));
    checks.push_back(yield_unless_neither(
      make_check("engines.crack_initiation_side", o.crack_initiation == s.crack_initiation ? 1.0 : 0.0, 1.0,
                 0.0, ToleranceKind::absolute,
                 "the crack starts on the same side (centre or edge): " + s.crack_initiation + " and " +
                   o.crack_initiation),
      (s.crack_initiation.empty() || s.crack_initiation == "none") &&
        (o.crack_initiation.empty() || o.crack_initiation == "none")));
    // After the first break the cascade is dynamic: each break sends a wave
    // whose damping and second-order terms differ, and the order of near-
    // simultaneous breaks can swap. Reported, not in the verdict.
    const std::string cascade = "after the first break the cascade is dynamic: the waves of each break "
                                "are damped differently, and breaks that are nearly simultaneous can swap";
    if (std::isfinite(s.crack_advance) || std::isfinite(o.crack_advance))
      {
        Check advance = make_check("engines.crack_advance", o.crack_advance, s.crack_advance, 0.2,
                                   ToleranceKind::absolute,
                                   "the main crack's extent (r/R) at the end: the same within 0.2 R");
        advance.advisory = true;
        checks.push_back(with_explanation(advance, cascade));
      }
    Check breaks = make_check("engines.breaks", double(o.breaks), double(s.breaks), 0.25, ToleranceKind::relative,
                              "bonds broken by the end: the same within a quarter");
    breaks.advisory = true;
    checks.push_back(with_explanation(breaks, cascade));
    if (!s.broken_bonds.empty())
      {
        Check order = make_check("engines.breaks_in_the_same_order",
                                 double(breaks_in_the_same_order(s.broken_bonds, o.broken_bonds)) /
                                   double(s.broken_bonds.size()),
                                 1.0, 0.5, ToleranceKind::at_least,
                                 "the fraction of swellcheck's breaks, from the first on, that the other engine "
                                 "broke bond for bond in the same order: at least half");
        order.advisory = true;
        checks.push_back(with_explanation(order, cascade));
      }
    return checks;
  }
} // namespace swellcheck::compare
