// The paper's statistics of its sample (solid fraction ~0.89, coordination
// ~3.8) against the sample a run used.
#pragma once

#include "compare/check.h"
#include "compare/paper_numbers.h"

#include <vector>

namespace swellcheck::compare
{
  /// sample.coordination (counted) and sample.solid_fraction (advisory: the
  /// paper's 0.89 is out of reach of its own diameters, see the note).
  std::vector<Check> sample_checks(double solid_fraction, double coordination);
} // namespace swellcheck::compare
