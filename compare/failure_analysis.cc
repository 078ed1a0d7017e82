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
    return {first->time, first->r_over_R, first->r_over_R < 0.5 ? "center" : "edge", first->position};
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

  double FailureZone::mean() const
  {
    if (tensile_forces.empty())
      return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (const double f : tensile_forces)
      sum += f;
    return sum / double(tensile_forces.size());
  }

  FailureZone failure_zone(const std::vector<ContactForce> &contacts, const Point &centre, const double radius)
  {
    if (!(radius > 0.0))
      throw std::invalid_argument("failure_zone: the radius must be positive");
    FailureZone zone;
    zone.centre = centre;
    zone.radius = radius;
    for (const auto &c : contacts)
      {
        if (!c.bonded || !(c.normal_force < 0.0))
          continue;
        zone.strongest = std::max(zone.strongest, -c.normal_force);
        if (std::hypot(c.position.x - centre.x, c.position.y - centre.y) <= radius)
          zone.tensile_forces.push_back(-c.normal_force);
      }
    return zone;
  }

  Strength tensile_strength(const double sigma_y, const ContactStatistics &statistics,
                            const double normal_yield_force, const FailureZone &zone,
                            const TensileForces &sample_at_failure)
  {
    Strength s;
    s.sigma_y     = sigma_y;
    s.sigma_th    = statistics.contacts_per_area * statistics.mean_branch_length * normal_yield_force;
    s.ratio       = s.sigma_th / sigma_y;
    s.force_ratio        = zone.strongest / zone.mean();
    s.force_ratio_sample = sample_at_failure.strongest / sample_at_failure.mean;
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
