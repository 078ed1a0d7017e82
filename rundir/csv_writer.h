// CSV files of the run directory: a header, then rows of numbers at full
// precision (%.17g, so that a double reads back bit for bit) or text.
#pragma once

#include <initializer_list>
#include <iosfwd>
#include <string>
#include <vector>

namespace swellcheck::rundir
{
  /// One CSV cell: a number (written at %.17g) or a text (written as is; it
  /// must not hold a comma, a quote or a line break).
  class CsvCell
  {
  public:
    CsvCell(double value);
    CsvCell(int value);
    CsvCell(unsigned int value);
    CsvCell(long value);
    CsvCell(unsigned long value);
    CsvCell(unsigned long long value);
    CsvCell(bool value);
    CsvCell(const char *text);
    CsvCell(const std::string &text);

    const std::string &text() const { return text_; }

  private:
    std::string text_;
  };

  class CsvWriter
  {
  public:
    CsvWriter(std::ostream &out, const std::vector<std::string> &columns);
    /// Writes one row; throws std::logic_error if it has the wrong width.
    void row(std::initializer_list<CsvCell> cells);
    void row(const std::vector<CsvCell> &cells);

  private:
    std::ostream &out_;
    std::size_t   columns_;
  };

  /// %.17g
  std::string full_precision(double value);
} // namespace swellcheck::rundir
