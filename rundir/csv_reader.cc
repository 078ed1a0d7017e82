#include "rundir/csv_reader.h"

#include "rundir/errors.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace swellcheck::rundir
{
  namespace
  {
    std::vector<std::string> split(const std::string &line)
    {
      std::vector<std::string> cells;
      std::string              cell;
      std::istringstream       in(line);
      while (std::getline(in, cell, ','))
        cells.push_back(cell);
      if (!line.empty() && line.back() == ',')
        cells.emplace_back();
      return cells;
    }
  } // namespace

  std::string read_text_file(const std::filesystem::path &path)
  {
    std::error_code error;
    if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
      throw InputError(path.string() + ": not a regular file (a directory or device where a file belongs)");
    // POSIX reads: a stream would take a read error (EIO from
    // /proc/self/mem, a failing disk) for the end of an empty file.
    const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0)
      throw InputError(path.string() + ": cannot be read (" + std::strerror(errno) + ")");
    std::string text;
    char        buffer[65536];
    for (;;)
      {
        const ssize_t got = ::read(descriptor, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR)
          continue;
        if (got < 0)
          {
            const std::string why = std::strerror(errno);
            ::close(descriptor);
            throw InputError(path.string() + ": cannot be read (" + why + ")");
          }
        if (got == 0)
          break;
        text.append(buffer, std::size_t(got));
      }
    ::close(descriptor);
    return text;
  }

  CsvTable CsvTable::read(const std::filesystem::path &path)
  {
    return CsvTable(read_text_file(path), path.string());
  }

  CsvTable::CsvTable(const std::string &text, const std::string &file)
    : file_(file)
  {
    // A UTF-8 byte-order mark and CRLF line ends are accepted.
    std::istringstream in(text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text);
    std::string        line;
    if (std::getline(in, line) && !line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      throw InputError(file + ": empty, expected a header line of column names");
    const auto header = split(line);
    for (std::size_t i = 0; i < header.size(); ++i)
      if (!columns_.emplace(header[i], i).second)
        throw InputError(file + ": line 1: column '" + printable(header[i]) + "' appears twice");
    std::size_t number = 1;
    while (std::getline(in, line))
      {
        ++number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        if (line.empty())
          continue;
        auto cells = split(line);
        if (cells.size() != header.size())
          throw InputError(file + ": line " + std::to_string(number) + ": " +
                           std::to_string(cells.size()) + " values, expected " +
                           std::to_string(header.size()) + " (one per column of the header)");
        cells_.push_back(std::move(cells));
      }
  }

  void CsvTable::require_columns(const std::vector<std::string> &columns) const
  {
    std::string missing;
    for (const auto &name : columns)
      if (!columns_.count(name))
        missing += (missing.empty() ? "" : ", ") + name;
    if (!missing.empty())
      throw InputError(file_ + ": missing column(s) " + missing + " (expected columns: " + [&] {
                         std::string all;
                         for (const auto &name : columns)
                           all += (all.empty() ? "" : ",") + name;
                         return all;
                       }() + ")");
  }

  std::size_t CsvTable::column(const std::string &name) const
  {
    const auto found = columns_.find(name);
    if (found == columns_.end())
      throw InputError(file_ + ": no column '" + name + "'");
    return found->second;
  }

  const std::string &CsvTable::text(const std::size_t row, const std::string &name) const
  {
    return cells_.at(row).at(column(name));
  }

  double CsvTable::number(const std::size_t row, const std::string &name) const
  {
    const std::string &cell = text(row, name);
    char              *end  = nullptr;
    errno                   = 0;
    const double value      = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(value))
      throw InputError(file_ + ": line " + std::to_string(line(row)) + ", column " + name +
                       ": '" + printable(cell) + "' is not a finite number");
    return value;
  }

  std::uint64_t CsvTable::unsigned_integer(const std::size_t row, const std::string &name) const
  {
    const std::string &cell = text(row, name);
    char              *end  = nullptr;
    errno                   = 0;
    const auto value        = std::strtoull(cell.c_str(), &end, 10);
    if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || cell[0] == '-')
      throw InputError(file_ + ": line " + std::to_string(line(row)) + ", column " + name +
                       ": '" + printable(cell) + "' is not a non-negative integer");
    return value;
  }
} // namespace swellcheck::rundir
