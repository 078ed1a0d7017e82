#include "compare/check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::compare
{
  bool passes(const double value, const double reference, const double tolerance,
              const ToleranceKind kind)
  {
    if (!std::isfinite(value) || !std::isfinite(reference) || !(tolerance >= 0.0) ||
        !std::isfinite(tolerance))
      return false;
    const double difference = value - reference;
    switch (kind)
      {
        case ToleranceKind::absolute:
          return std::abs(difference) <= tolerance;
        case ToleranceKind::relative:
          return std::abs(difference) <= tolerance * std::abs(reference);
        case ToleranceKind::at_most:
          return difference <= tolerance;
        case ToleranceKind::at_least:
          return difference >= -tolerance;
        case ToleranceKind::factor:
          // A band of ratios: for positive references only.
          return reference > 0.0 && tolerance >= 1.0 && value * tolerance >= reference &&
                 value <= reference * tolerance;
      }
    throw std::logic_error("unhandled ToleranceKind");
  }

  double tolerance_used(const Check &c)
  {
    if (!std::isfinite(c.value) || !std::isfinite(c.reference) || !std::isfinite(c.tolerance))
      return NAN;
    double excess = 0.0, band = c.tolerance;
    switch (c.kind)
      {
        case ToleranceKind::absolute:
          excess = std::abs(c.value - c.reference);
          break;
        case ToleranceKind::relative:
          excess = std::abs(c.value - c.reference);
          band   = c.tolerance * std::abs(c.reference);
          break;
        case ToleranceKind::at_most:
          excess = c.value - c.reference;
          break;
        case ToleranceKind::at_least:
          excess = c.reference - c.value;
          break;
        case ToleranceKind::factor:
          if (!(c.reference > 0.0 && c.value > 0.0 && c.tolerance >= 1.0))
            return passes(c.value, c.reference, c.tolerance, c.kind) ? 0.0 : INFINITY;
          excess = std::abs(std::log(c.value / c.reference));
          band   = std::log(c.tolerance);
          break;
      }
    if (band > 0.0)
      return excess / band;
    return excess > 0.0 ? INFINITY : (excess == 0.0 ? 0.0 : -INFINITY);
  }

  Check make_check(const std::string &name,
                   const double       value,
                   const double       reference,
                   const double       tolerance,
                   const ToleranceKind kind,
                   const std::string &note)
  {
    Check check{name, value, reference, tolerance, kind, false, note};
    check.pass = passes(value, reference, tolerance, kind);
    // A number the run could not give is a failed check with its reason,
    // never an exception: a run far from the model must still get a verdict.
    if (!std::isfinite(value))
      check.reason = "the value could not be computed from this run (" + std::to_string(value) + ")";
    else if (!std::isfinite(reference))
      check.reason = "the reference could not be computed from this run (" + std::to_string(reference) + ")";
    else if (!(tolerance >= 0.0) || !std::isfinite(tolerance) ||
             (kind == ToleranceKind::factor && tolerance < 1.0))
      check.reason = "the tolerance derived from this run is not a valid bound (" +
                     std::to_string(tolerance) + ")";
    return check;
  }

  Check failed_check(const std::string &name, const std::string &note, const std::string &reason)
  {
    Check check{name, NAN, NAN, NAN, ToleranceKind::absolute, false, note};
    check.reason = reason;
    return check;
  }

  Check not_applicable_check(const std::string &name, const std::string &note,
                             const std::string &reason)
  {
    Check check{name, NAN, NAN, NAN, ToleranceKind::absolute, false, note};
    check.applicable = false;
    check.reason     = reason;
    return check;
  }

  bool all_pass(const std::vector<Check> &checks)
  {
    bool counted = false;
    for (const auto &check : checks)
      {
        if (check.advisory || !check.applicable)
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
        case ToleranceKind::factor:
          return "factor";
      }
    throw std::logic_error("unhandled ToleranceKind");
  }

  ToleranceKind tolerance_kind_from_string(const std::string &text)
  {
    for (const auto kind : {ToleranceKind::absolute, ToleranceKind::relative, ToleranceKind::at_most,
                            ToleranceKind::at_least, ToleranceKind::factor})
      if (to_string(kind) == text)
        return kind;
    throw std::invalid_argument("unknown tolerance kind '" + text +
                                "' (expected absolute, relative, at most, at least or factor)");
  }

  std::string reason_number(const double value)
  {
    std::ostringstream out;
    out << value;
    return out.str();
  }
} // namespace swellcheck::compare
