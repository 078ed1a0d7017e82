// Reading the run directory's CSV files back, with errors that name the
// file, the line and the column.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace swellcheck::rundir
{
  class CsvTable
  {
  public:
    /// Parses CSV text (a header line, then rows of the same width).
    /// `file` names the source in messages. Throws InputError.
    CsvTable(const std::string &text, const std::string &file);

    static CsvTable read(const std::filesystem::path &path);

    std::size_t rows() const { return cells_.size(); }
    const std::string &file() const { return file_; }

    /// Throws InputError naming the file and the missing columns.
    void require_columns(const std::vector<std::string> &columns) const;

    double        number(std::size_t row, const std::string &column) const;
    std::uint64_t unsigned_integer(std::size_t row, const std::string &column) const;
    const std::string &text(std::size_t row, const std::string &column) const;
    /// The line of the file that holds a row (the header is line 1).
    std::size_t line(std::size_t row) const { return row + 2; }

  private:
    std::size_t column(const std::string &name) const;

    std::string                           file_;
    std::map<std::string, std::size_t>    columns_;
    std::vector<std::vector<std::string>> cells_;
  };

  /// Reads a whole file; throws InputError if it cannot be read.
  std::string read_text_file(const std::filesystem::path &path);
} // namespace swellcheck::rundir
