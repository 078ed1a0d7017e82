#include "rundir/csv_writer.h"

#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace swellcheck::rundir
{
  std::string full_precision(const double value)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
  }

  CsvCell::CsvCell(const double value) : text_(full_precision(value)) {}
  CsvCell::CsvCell(const int value) : text_(std::to_string(value)) {}
  CsvCell::CsvCell(const unsigned int value) : text_(std::to_string(value)) {}
  CsvCell::CsvCell(const long value) : text_(std::to_string(value)) {}
  CsvCell::CsvCell(const unsigned long value) : text_(std::to_string(value)) {}
  CsvCell::CsvCell(const unsigned long long value) : text_(std::to_string(value)) {}
  CsvCell::CsvCell(const bool value) : text_(value ? "1" : "0") {}
  CsvCell::CsvCell(const char *text) : CsvCell(std::string(text)) {}
  CsvCell::CsvCell(const std::string &text) : text_(text)
  {
    if (text.find_first_of(",\"\n\r") != std::string::npos)
      throw std::logic_error("CSV text cell '" + text + "' holds a comma, quote or line break");
  }

  CsvWriter::CsvWriter(std::ostream &out, const std::vector<std::string> &columns)
    : out_(out)
    , columns_(columns.size())
  {
    for (std::size_t i = 0; i < columns.size(); ++i)
      out_ << (i ? "," : "") << columns[i];
    out_ << '\n';
  }

  void CsvWriter::row(const std::initializer_list<CsvCell> cells)
  {
    row(std::vector<CsvCell>(cells));
  }

  void CsvWriter::row(const std::vector<CsvCell> &cells)
  {
    if (cells.size() != columns_)
      throw std::logic_error("CSV row of " + std::to_string(cells.size()) + " cells for " +
                             std::to_string(columns_) + " columns");
    for (std::size_t i = 0; i < cells.size(); ++i)
      out_ << (i ? "," : "") << cells[i].text();
    out_ << '\n';
  }
} // namespace swellcheck::rundir
