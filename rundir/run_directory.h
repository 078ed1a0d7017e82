// The run directory DIR/SCENE/ (DESIGN.md section 3). Every file is written
// under a temporary name and renamed into place only once complete, so a
// run that fails or is interrupted never leaves a file that looks finished.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace swellcheck::rundir
{
  /// Writes `path` atomically: `write` fills a stream on a temporary file in
  /// the same directory, which replaces `path` only if `write` returns and
  /// the data reached the disk. On an exception the temporary file is
  /// removed and any earlier `path` is left as it was. Parent directories
  /// are created. SIGINT and SIGTERM during the write remove the temporary
  /// file before the process ends.
  void write_file_atomically(const std::filesystem::path                &path,
                             const std::function<void(std::ostream &)> &write);

  /// The first half of write_file_atomically: the complete file under
  /// temporary_name(path), returned; renaming it to `path` is the caller's
  /// (files that must appear together). On an exception nothing is left.
  std::filesystem::path write_staged_file(const std::filesystem::path                &path,
                                          const std::function<void(std::ostream &)> &write);

  /// The name under which `path` is written while incomplete.
  std::filesystem::path temporary_name(const std::filesystem::path &path);

  /// What marks DIR's pages as swellcheck's own (reports/ writes them): only
  /// files that hold it are removed as stale, never a user's.
  inline constexpr const char *html_generator_tag = "<meta name=\"generator\" content=\"swellcheck\">";
  inline constexpr const char *junit_suites_tag   = "<testsuites name=\"swellcheck\"";

  /// DIR made if need be and proved writable (a probe file written and
  /// removed); InputError naming DIR and the reason otherwise (a regular
  /// file, /proc, a read-only place). `option` names where DIR came from.
  void require_writable_directory(const std::filesystem::path &dir, const std::string &option);

  class RunDirectory
  {
  public:
    /// DIR/SCENE; nothing is created until something is written.
    RunDirectory(const std::filesystem::path &out, const std::string &scene);

    const std::filesystem::path &root() const { return root_; }
    std::filesystem::path        path(const std::string &relative) const { return root_ / relative; }

    void write(const std::string &relative, const std::function<void(std::ostream &)> &write) const;
    void write_text(const std::string &relative, const std::string &text) const;

    /// Removes everything that states a verdict of an earlier run:
    /// SCENE/summary.json, SCENE/report/index.html, and DIR/index.html and
    /// DIR/checks.xml when swellcheck wrote them (they speak for every
    /// scene of DIR; verify and `report DIR` write them anew from the
    /// results). Also removes the temporaries (*.tmp.PID) that a process
    /// no longer running left in SCENE and DIR. Called when a stage starts,
    /// so a stale verdict never stands beside new, possibly partial, results.
    void invalidate_verdicts() const;

  private:
    std::filesystem::path root_;
  };
} // namespace swellcheck::rundir
