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
    at_least, ///< value >= reference - tolerance (one-sided bound)
    factor    ///< reference / tolerance <= value <= reference x tolerance (tolerance >= 1, reference > 0)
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
    /// False for a check that this scene cannot have (a field without
    /// failure, an elastic-only scene): listed with the reason, never
    /// silently left out, and not part of the verdict.
    bool applicable = true;
    /// Why the check failed other than by its value (not reached, not
    /// computable), or why it does not apply; empty otherwise.
    std::string reason;
  };

  /// Builds a check and decides it. A value, reference or tolerance that is
  /// not a finite number (a tolerance also not negative) never passes, and
  /// the reason says which.
  Check make_check(const std::string &name,
                   double             value,
                   double             reference,
                   double             tolerance,
                   ToleranceKind      kind,
                   const std::string &note);

  /// A check that failed without a value: what it measures (`note`) could
  /// not be measured, for `reason` (e.g. no bond broke by the end of the run).
  Check failed_check(const std::string &name, const std::string &note, const std::string &reason);

  /// A check this scene does not have, listed with the reason.
  Check not_applicable_check(const std::string &name, const std::string &note,
                             const std::string &reason);

  /// Whether a check with these numbers passes (the rule of make_check;
  /// tests recompute the pass flags of a summary with it).
  bool passes(double value, double reference, double tolerance, ToleranceKind kind);

  /// How much of its tolerance a check uses: 0 on the reference, 1 at the
  /// edge of the band, above 1 outside it (one-sided kinds: negative inside
  /// the bound); infinite for a zero tolerance exceeded, NaN without numbers.
  double tolerance_used(const Check &check);

  /// True only if there is at least one applicable check that is not
  /// advisory and every such check passes.
  bool all_pass(const std::vector<Check> &checks);

  std::string to_string(ToleranceKind kind);
  /// A number as a reason or claim quotes it: six significant digits.
  std::string reason_number(double value);
  /// The kind named by to_string; std::invalid_argument for any other text.
  ToleranceKind tolerance_kind_from_string(const std::string &text);
} // namespace swellcheck::compare
