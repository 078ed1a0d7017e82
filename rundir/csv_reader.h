// Reading the run directory's CSV files back, with errors that name the
// file, the line and the column.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace swellcheck::rundir
{
  class CsvTable
  {
  public:
    /// Parses CSV text (a header line, then rows of the same width).
    /// `file` names the source in messages. Throws InputError.
    CsvTable(const std::string &text, const std::string &file);
    /// The same, taking the text over (no copy of a large file's text).
    CsvTable(std::string &&text, const std::string &file);

    static CsvTable read(const std::filesystem::path &path);

    std::size_t rows() const { return row_begin_.size(); }
    const std::string &file() const { return file_; }

    /// Throws InputError naming the file and the missing columns.
    void require_columns(const std::vector<std::string> &columns) const;

    double        number(std::size_t row, const std::string &column) const;
    std::uint64_t unsigned_integer(std::size_t row, const std::string &column) const;
    std::string   text(std::size_t row, const std::string &column) const;
    /// The line of the file that holds a row (the header is line 1).
    /// The file line of data row `row` (blank lines are skipped).
    std::size_t line(std::size_t row) const { return row_line_.at(row); }

  private:
    void parse();
    std::size_t column(const std::string &name) const;
    /// Cell `column` of data row `row`, a view into text_ (checked).
    std::string_view cell(std::size_t row, std::size_t column) const;

    std::string                        file_;
    std::map<std::string, std::size_t> columns_;
    /// The file's text and where each data row starts in it: the cells are
    /// found when asked for, so that a table costs its text and 8 bytes a
    /// row (a string per cell took 90 MB for a 100000-disk sample's bonds).
    std::string              text_;
    std::vector<std::size_t> row_begin_, row_line_;
  };

  /// Reads a whole file; throws InputError if it cannot be read.
  std::string read_text_file(const std::filesystem::path &path);
} // namespace swellcheck::rundir
