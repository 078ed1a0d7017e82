#include "compare/check.h"

#include <cmath>
#include <stdexcept>

namespace swellcheck::compare
{
  Check make_check(const std::string &name,
                   const double       value,
                   const double       reference,
                   const double       tolerance,
                   const ToleranceKind kind,
                   const std::string &note)
  {
    if (!(tolerance >= 0.0))
      throw std::invalid_argument("check '" + name +
                                  "': tolerance must be a non-negative number");
    Check check{name, value, reference, tolerance, kind, false, note};
    if (!std::isfinite(value) || !std::isfinite(reference))
      return check;
    const double difference = value - reference;
    switch (kind)
      {
        case ToleranceKind::absolute:
          check.pass = std::abs(difference) <= tolerance;
          break;
        case ToleranceKind::relative:
          check.pass = std::abs(difference) <= tolerance * std::abs(reference);
          break;
        case ToleranceKind::at_most:
          check.pass = difference <= tolerance;
          break;
        case ToleranceKind::at_least:
          check.pass = difference >= -tolerance;
          break;
      }
    return check;
  }

  bool all_pass(const std::vector<Check> &checks)
  {
    bool counted = false;
    for (const auto &check : checks)
      {
        if (check.advisory)
          continue;
        counted = true;
        if (!check.pass)
          return false;
      }
    return counted;
  }

  std::string to_string(const ToleranceKind kind)
  {
    switch (kind)
      {
        case ToleranceKind::absolute:
          return "absolute";
        case ToleranceKind::relative:
          return "relative";
        case ToleranceKind::at_most:
          return "at most";
        case ToleranceKind::at_least:
          return "at least";
      }
    throw std::logic_error("unhandled ToleranceKind");
  }
} // namespace swellcheck::compare
