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
                                      const double minimum_diameter)
  {
    // The two laws are the same linear bond law at first order in the
    // displacements; they differ at second order (exact edge-point springs
    // and the geometric term of a turning normal against YADE's incremental
    // springs), by at most the largest elastic strain of a bond,
    // f_n^y / (E_n D_min) = 1e-3 for the paper's law. The quasi-static
    // quantities are held to ten times that.
    const double law_order   = 1e-3;
    const double quasistatic = 10.0 * law_order;
    const std::string laws =
      "the laws differ at second order in the bond displacements (about 1e-3 of the force at yield: "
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
    checks.push_back(with_explanation(
      make_check("engines.E", o.E, s.E, quasistatic, ToleranceKind::relative,
                 "E fitted to the other engine's profiles against swellcheck's on the same sample and "
                 "snapshot times; ten times the laws' second-order difference"),
      laws));
    const double until = std::min(s.broke ? s.first_break_time : std::numeric_limits<double>::infinity(),
                                  o.broke ? o.first_break_time : std::numeric_limits<double>::infinity());
    checks.push_back(with_explanation(
      make_check("engines.radius_difference_over_growth",
                 largest_relative_difference(s.radius_t, s.radius, o.radius_t, o.radius, until, 1.0), 0.0,
                 quasistatic, ToleranceKind::at_most,
                 "largest |R_other(t) - R(t)| before the first break, over the largest growth R(t) - R0 "
                 "there; ten times the laws' second-order difference"),
      laws));
    checks.push_back(with_explanation(
      make_check("engines.sigma_max_difference",
                 largest_relative_difference(s.sigma_t, s.sigma_max, o.sigma_t, o.sigma_max, until, 0.0), 0.0,
                 quasistatic, ToleranceKind::at_most,
                 "largest |sigma_max,other(t) - sigma_max(t)| of the coarse-grained stress before the "
                 "first break, over the largest sigma_max there; ten times the laws' difference"),
      laws));
    if (!s.broke || !o.broke)
      {
        const std::string which = !s.broke && !o.broke ? "neither engine broke a bond"
                                  : !s.broke           ? s.engine + " broke no bond"
                                                       : o.engine + " broke no bond";
        if (s.broke != o.broke)
          checks.push_back(failed_check("engines.first_break_time", "the first break's time", which));
        else
          checks.push_back(not_applicable_check("engines.first_break_time", "the first break's time", which));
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
    checks.push_back(with_explanation(
      make_check("engines.first_break_distance",
                 std::hypot(o.first_break_x - s.first_break_x, o.first_break_y - s.first_break_y) /
                   minimum_diameter,
                 0.0, 0.5, ToleranceKind::at_most,
                 "distance between the two first breaks' contact points, in D_min: under half a diameter "
                 "is the same bond (neighbouring contacts are about D_min apart)"),
      yield));
    checks.push_back(with_explanation(
      make_check("engines.strength_ratio", o.strength_ratio, s.strength_ratio, quasistatic,
                 ToleranceKind::relative,
                 "sigma_th / sigma_y at crack initiation; ten times the laws' difference"),
      yield));
    checks.push_back(with_explanation(
      make_check("engines.force_ratio", o.force_ratio, s.force_ratio, quasistatic, ToleranceKind::relative,
                 "strongest over mean tensile force of the failure zone at initiation; ten times the "
                 "laws' difference"),
      yield));
    checks.push_back(with_explanation(
      make_check("engines.crack_initiation_side", o.crack_initiation == s.crack_initiation ? 1.0 : 0.0, 1.0,
                 0.0, ToleranceKind::absolute,
                 "the crack starts on the same side (centre or edge): " + s.crack_initiation + " and " +
                   o.crack_initiation),
      yield));
    // After the first break the cascade is dynamic: each break sends a wave
    // whose damping and second-order terms differ, and the order of near-
    // simultaneous breaks can swap. Reported, not in the verdict.
    const std::string cascade = "after the first break the cascade is dynamic: the waves of each break "
                                "are damped differently, and breaks that are nearly simultaneous can swap";
    Check advance = make_check("engines.crack_advance", o.crack_advance, s.crack_advance, 0.2,
                               ToleranceKind::absolute,
                               "the main crack's extent (r/R) at the end: the same within 0.2 R");
    advance.advisory = true;
    checks.push_back(with_explanation(advance, cascade));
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
