// What this build of swellcheck is, and what it was built with.
#pragma once

#include <string>

namespace swellcheck::rundir
{
  /// Several lines: swellcheck's version and git commit, then the versions
  /// of deal.II, SUNDIALS, GSL and Eigen, the compiler and the build type.
  std::string version_text();

  /// swellcheck's version and commit on one line, e.g. "0.1.0 (abc123def456)".
  std::string version_line();
} // namespace swellcheck::rundir
