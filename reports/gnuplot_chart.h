// Charts drawn by gnuplot: a script and its data files are written into a
// temporary directory, gnuplot runs on them as a child process (svg
// terminal) and the SVG it wrote is read back.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace swellcheck::reports
{
  /// gnuplot is missing, or failed on a script.
  class GnuplotError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  struct GnuplotChart
  {
    unsigned width  = 720; ///< pixels
    unsigned height = 480;
    /// Data files by name, e.g. {"profile.dat", "0.1 0.2\n..."}; the script
    /// refers to them by these names (gnuplot runs in their directory).
    std::map<std::string, std::string> data;
    /// Everything after `set terminal` and `set output`: settings and plot.
    std::string script;
  };

  /// Runs `program` (gnuplot) on the chart and returns the SVG it drew.
  /// Throws GnuplotError with gnuplot's own message if it fails, and with
  /// what to install if `program` cannot be found.
  std::string render_chart_svg(const GnuplotChart &chart, const std::string &program = "gnuplot");

  /// A gnuplot string literal: the text in single quotes ('' for ').
  std::string gnuplot_quote(const std::string &text);
} // namespace swellcheck::reports
