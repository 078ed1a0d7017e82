// Running another program as a child process (gnuplot for the report's
// charts, yade for the DEM stage by YADE): no shell, so no quoting; standard
// input from /dev/null, standard output and error to a log file.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace swellcheck::rundir
{
  /// The program could not be started (not found on PATH, not executable).
  class ChildNotStarted : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// Runs `program` (looked up on PATH) with `arguments` and waits for it;
  /// returns the wait status (WIFEXITED, WEXITSTATUS). Throws
  /// ChildNotStarted with the reason if it cannot be started.
  int run_child_process(const std::string &program, const std::vector<std::string> &arguments,
                        const std::filesystem::path &log);
} // namespace swellcheck::rundir
