// A check as summary.json holds it (DESIGN.md section 3: checks [{name,
// value, reference, tolerance, pass, ...}]), both ways, in one place: the
// compare stage writes it, the run index and JUnit XML read it back.
#pragma once

#include "compare/check.h"
#include "compare/reproduction.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace swellcheck::rundir
{
  /// Numbers that are not finite are written as null.
  nlohmann::json check_to_json(const compare::Check &check);

  /// The checks of a summary's array `checks`; InputError naming `where`
  /// and what was expected if an entry is malformed.
  std::vector<compare::Check> checks_from_json(const nlohmann::json &checks, const std::string &where);

  /// The reproduction table: [{claim, paper, value, interval [lo, hi],
  /// status ("reproduced" | "not reproduced"), reason, interval_from}].
  nlohmann::json claims_to_json(const std::vector<compare::Claim> &claims);

  /// summary.json's reproduction array back (an absent array: none).
  std::vector<compare::Claim> claims_from_json(const nlohmann::json &summary, const std::string &where);
} // namespace swellcheck::rundir
