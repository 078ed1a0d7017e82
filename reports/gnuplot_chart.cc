#include "reports/gnuplot_chart.h"

#include "rundir/child_process.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <sys/wait.h>

namespace swellcheck::reports
{
  namespace
  {
    // A fresh temporary directory, removed with everything in it.
    class TemporaryDirectory
    {
    public:
      TemporaryDirectory()
      {
        std::string pattern = (std::filesystem::temp_directory_path() / "swellcheck-chart-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
          throw GnuplotError("cannot create a temporary directory for gnuplot: " +
                             std::string(std::strerror(errno)));
        path_ = pattern;
      }
      ~TemporaryDirectory()
      {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
      }
      TemporaryDirectory(const TemporaryDirectory &)            = delete;
      TemporaryDirectory &operator=(const TemporaryDirectory &) = delete;
      const std::filesystem::path &path() const { return path_; }

    private:
      std::filesystem::path path_;
    };

    void write_file(const std::filesystem::path &path, const std::string &text)
    {
      std::ofstream out(path, std::ios::binary);
      out << text;
      if (!out)
        throw GnuplotError(path.string() + ": cannot be written");
    }

    std::string read_file(const std::filesystem::path &path)
    {
      std::ifstream      in(path, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      return text.str();
    }

  } // namespace

  std::string gnuplot_quote(const std::string &text)
  {
    std::string out = "'";
    for (const char c : text)
      out += (c == '\'') ? std::string("''") : std::string(1, c);
    return out + "'";
  }

  std::string render_chart_svg(const GnuplotChart &chart, const std::string &program)
  {
    const TemporaryDirectory directory;
    for (const auto &[name, text] : chart.data)
      write_file(directory.path() / name, text);
    std::ostringstream script;
    script << "cd " << gnuplot_quote(directory.path().string()) << "\n"
           << "set terminal svg size " << chart.width << "," << chart.height
           << " enhanced font 'Helvetica,13' background rgb 'white'\n"
           << "set output 'chart.svg'\n"
           << chart.script << "\nunset output\n";
    write_file(directory.path() / "chart.gp", script.str());

    const auto log    = directory.path() / "gnuplot.log";
    // No portable chdir for a child: the script is given by absolute path
    // and starts with a `cd` into its directory.
    const int status = [&] {
      try
        {
          return rundir::run_child_process(program, {(directory.path() / "chart.gp").string()}, log);
        }
      catch (const rundir::ChildNotStarted &error)
        {
          throw GnuplotError(std::string(error.what()) + ": the report's charts are drawn by gnuplot; install it "
                                                         "(Debian: apt-get install gnuplot-nox) or put it on PATH");
        }
    }();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      {
        // posix_spawnp reports a missing program through the child's exit
        // status 127 on some C libraries.
        if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
          throw GnuplotError("cannot run " + program +
                             ": the report's charts are drawn by gnuplot; install it "
                             "(Debian: apt-get install gnuplot-nox) or put it on PATH");
        throw GnuplotError(program + " failed (" +
                           (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : std::string("killed by a signal")) +
                           ") on a report chart:\n" + read_file(log));
      }
    std::string svg = read_file(directory.path() / "chart.svg");
    if (svg.find("<svg") == std::string::npos)
      throw GnuplotError(program + " wrote no SVG for a report chart:\n" + read_file(log));
    return svg;
  }
} // namespace swellcheck::reports
