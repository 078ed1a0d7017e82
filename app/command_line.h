// The swellcheck command line (DESIGN.md section 3).
#pragma once

#include <iosfwd>

namespace swellcheck::app
{
  /// Parses and runs one swellcheck command; returns its exit status
  /// (rundir/errors.h). Output goes to `out`, messages to `err`.
  int run_command_line(int argc, const char *const *argv, std::ostream &out, std::ostream &err);
} // namespace swellcheck::app
