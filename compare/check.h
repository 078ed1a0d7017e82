// One verification check: a measured value against a reference, within a
// tolerance whose justification lives where the check is made.
#pragma once

#include <string>
#include <vector>

namespace swellcheck::compare
{
  /// How the tolerance is applied.
  enum class ToleranceKind
  {
    absolute, ///< |value - reference| <= tolerance
    relative, ///< |value - reference| <= tolerance |reference|
    at_most,  ///< value <= reference + tolerance (one-sided bound)
    at_least  ///< value >= reference - tolerance (one-sided bound)
  };

  struct Check
  {
    std::string   name;
    double        value     = 0.0;
    double        reference = 0.0;
    double        tolerance = 0.0;
    ToleranceKind kind      = ToleranceKind::absolute;
    bool          pass      = false;
    std::string   note; ///< why this reference and tolerance
    /// Evaluated and reported like any check, but not part of the verdict:
    /// a claim of the paper that the model cannot meet for a stated reason
    /// (the note gives it). It still shows pass or FAIL.
    bool advisory = false;
  };

  /// Builds a check and decides it. A value or reference that is not finite
  /// never passes.
  Check make_check(const std::string &name,
                   double             value,
                   double             reference,
                   double             tolerance,
                   ToleranceKind      kind,
                   const std::string &note);

  /// True only if there is at least one check that is not advisory and
  /// every such check passes.
  bool all_pass(const std::vector<Check> &checks);

  std::string to_string(ToleranceKind kind);
} // namespace swellcheck::compare
