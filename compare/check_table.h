// The verification checks, one table: for each check its name, the kind of
// its tolerance, its reference, its tolerance rule and the reasoning behind
// both. Every check a run makes comes from here (make_table_check), so
// summary.json's note, the report and checks.xml say what is applied; a test
// recomputes every pass flag of a run from value, reference, kind and
// tolerance. The paper's reported numbers are not here: they are the
// reproduction table (compare/reproduction.h), which does not decide the
// exit status.
#pragma once

#include "compare/check.h"

#include <string>
#include <vector>

namespace swellcheck::compare
{
  struct CheckSpec
  {
    std::string   name;
    std::string   variant; ///< "" or the case it is for (swelling, shrinkage)
    ToleranceKind kind;
    std::string   reference; ///< what the value is compared with
    std::string   tolerance; ///< the rule that gives the tolerance
    std::string   reasoning; ///< why that reference and that tolerance
    std::string   scenes;    ///< the fields it belongs to: gradient, uniform, single-particle; unloaded (alpha = 0)

    /// The note a check of this spec carries: reference, tolerance, reasoning.
    std::string note() const;
  };

  /// Every verification check, in the order a report lists them.
  const std::vector<CheckSpec> &check_table();

  /// The spec of `name` (and `variant`); std::logic_error if there is none.
  const CheckSpec &check_spec(const std::string &name, const std::string &variant = "");

  /// A check of the table, decided (make_check) with the spec's kind and note.
  Check make_table_check(const std::string &name, double value, double reference, double tolerance,
                         const std::string &variant = "");

  /// A check of the table that could not be measured, for `reason`.
  /// The number the table states as the reference of a check (std::stod of
  /// its text), for the code that needs the same bound elsewhere.
  double table_number(const std::string &name, const std::string &variant = "");

  Check failed_table_check(const std::string &name, const std::string &reason,
                           const std::string &variant = "");

  /// A check of the table this scene does not have, for `reason`.
  Check not_applicable_table_check(const std::string &name, const std::string &reason,
                                   const std::string &variant = "");

  /// The table's checks of the fields other than `field`, listed as not
  /// applicable with `reason` (a scene lists every check, never drops one).
  std::vector<Check> checks_not_applicable_to(const std::string &field, const std::string &reason);
} // namespace swellcheck::compare
