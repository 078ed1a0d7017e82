#include "compare/failure_analysis.h"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swellcheck::compare
{
  CrackInitiation crack_initiation(const std::vector<BreakEvent> &breaks)
  {
    if (breaks.empty())
      throw std::invalid_argument("crack_initiation: no bond broke");
    const auto first = std::min_element(breaks.begin(), breaks.end(),
                                        [](const BreakEvent &a, const BreakEvent &b) {
                                          return a.time < b.time;
                                        });
    return {first->time, first->r_over_R, first->r_over_R < 0.5 ? "center" : "edge"};
  }

  std::vector<CrackFrontPoint> crack_front(const std::vector<BreakEvent> &breaks, const bool outward)
  {
    std::vector<BreakEvent> sorted = breaks;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const BreakEvent &a, const BreakEvent &b) { return a.time < b.time; });
    std::vector<CrackFrontPoint> front;
    double                       reached = outward ? -1.0 : 2.0;
    for (std::size_t i = 0; i < sorted.size(); ++i)
      {
        reached = outward ? std::max(reached, sorted[i].r_over_R)
                          : std::min(reached, sorted[i].r_over_R);
        front.push_back({sorted[i].time, reached, i + 1});
      }
    return front;
  }

  double first_break_time(const std::vector<BreakEvent> &breaks)
  {
    double first = std::numeric_limits<double>::infinity();
    for (const auto &b : breaks)
      first = std::min(first, b.time);
    return first;
  }

  ContactStatistics contact_statistics(const std::vector<ContactForce> &contacts,
                                       const Point &centre, const double inner, const double outer)
  {
    if (!(outer > inner) || inner < 0.0)
      throw std::invalid_argument("contact_statistics: need 0 <= inner < outer");
    ContactStatistics s;
    s.area            = 3.14159265358979323846 * (outer * outer - inner * inner);
    double sum_length = 0.0;
    for (const auto &c : contacts)
      {
        const double r = std::hypot(c.position.x - centre.x, c.position.y - centre.y);
        if (!c.bonded || r > outer || (inner > 0.0 && r <= inner))
          continue;
        ++s.contacts;
        sum_length += std::hypot(c.lx, c.ly);
      }
    s.contacts_per_area  = s.contacts / s.area;
    s.mean_branch_length = s.contacts > 0 ? sum_length / s.contacts : 0.0;
    return s;
  }

  Strength tensile_strength(const double sigma_y, const ContactStatistics &statistics,
                            const double normal_yield_force, const TensileForces &at_failure)
  {
    Strength s;
    s.sigma_y     = sigma_y;
    s.sigma_th    = statistics.contacts_per_area * statistics.mean_branch_length * normal_yield_force;
    s.ratio       = s.sigma_th / sigma_y;
    s.force_ratio = at_failure.strongest / at_failure.mean;
    return s;
  }

  LinearFit fit_line(const std::vector<double> &t, const std::vector<double> &y)
  {
    if (t.size() != y.size() || t.size() < 3)
      throw std::invalid_argument("fit_line: need at least three (t, y) pairs");
    LinearFit fit;
    double    cov00, cov01, cov11, sum_squares;
    gsl_fit_linear(t.data(), 1, y.data(), 1, t.size(), &fit.intercept, &fit.slope, &cov00, &cov01,
                   &cov11, &sum_squares);
    fit.slope_standard_error = std::sqrt(cov11);
    double mean = 0.0;
    for (const double v : y)
      mean += v;
    mean /= y.size();
    double total = 0.0;
    for (const double v : y)
      total += (v - mean) * (v - mean);
    // Constant (or NaN) data say nothing about linearity: NaN, which no
    // check passes.
    fit.r_squared = total > 0.0 ? 1.0 - sum_squares / total : std::numeric_limits<double>::quiet_NaN();
    return fit;
  }
} // namespace swellcheck::compare
