// `swellcheck lesson --out DIR`: the teaching page. Runs the lesson's small
// scenes (DIR/lesson/scenes/*.prm, each seconds) through every stage into
// DIR/lesson/runs/, and writes DIR/lesson/index.html (reports/lesson_page.h)
// from them, with the answers to its questions taken from the runs.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace swellcheck::pipeline
{
  /// Returns the exit status: 0 once the page is written (a lesson run's
  /// failed check is shown on the page, not an error), else what
  /// run_verify returned for a run that could not be made.
  int run_lesson(const std::filesystem::path &out, std::ostream &log);
} // namespace swellcheck::pipeline
