// The studies of `swellcheck study NAME --out DIR` (DESIGN.md section 3).
#pragma once

#include <filesystem>
#include <iosfwd>

namespace swellcheck::reports
{
  /// work-precision, continuum part (reports/study_work_precision.cc):
  /// writes DIR/study/work-precision/; returns exit_status::not_built_yet
  /// while its DEM part is not built.
  int run_work_precision_study(const std::filesystem::path &out, std::ostream &log);

  /// stability (reports/study_stability.cc): the DEM time-step/damping map
  /// and the continuum integrators towards the blow-up of R(t); writes
  /// DIR/study/stability/; returns exit_status::not_built_yet while its
  /// swelling-rate map is not built.
  int run_stability_study(const std::filesystem::path &out, std::ostream &log);
} // namespace swellcheck::reports
