#include "rundir/csv_reader.h"

#include "rundir/errors.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

namespace swellcheck::rundir
{
  namespace
  {
    /// Cell `column` of a line, as std::getline on ',' cuts them (a
    /// trailing comma ends in an empty cell); column < count_cells(line).
    std::string_view nth_cell(const std::string_view line, const std::size_t column)
    {
      std::size_t begin = 0;
      for (std::size_t c = 0; c < column; ++c)
        begin = line.find(',', begin) + 1;
      const std::size_t comma = line.find(',', begin);
      return line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    }

    /// The number of cells of a line (none in an empty one).
    std::size_t count_cells(const std::string_view line)
    {
      if (line.empty())
        return 0;
      std::size_t commas = 0;
      for (const char c : line)
        commas += c == ',';
      return commas + 1;
    }

    /// The line that starts at `begin` (without its '\n' and a '\r' before
    /// it), and where the next one starts.
    std::string_view line_at(const std::string &text, const std::size_t begin, std::size_t &next)
    {
      std::size_t end = text.find('\n', begin);
      next = end == std::string::npos ? text.size() : end + 1;
      if (end == std::string::npos)
        end = text.size();
      std::string_view line(text.data() + begin, end - begin);
      if (!line.empty() && line.back() == '\r')
        line.remove_suffix(1);
      return line;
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
    // One allocation for a regular file (growing by appends took twice its
    // size at the peak).
    if (const auto size = std::filesystem::file_size(path, error); !error)
      text.reserve(std::size_t(size));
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
    , text_(text)
  {
    parse();
  }

  CsvTable::CsvTable(std::string &&text, const std::string &file)
    : file_(file)
    , text_(std::move(text))
  {
    parse();
  }

  void CsvTable::parse()
  {
    // A UTF-8 byte-order mark and CRLF line ends are accepted.
    if (text_.rfind("\xEF\xBB\xBF", 0) == 0)
      text_.erase(0, 3);
    std::size_t next = 0;
    const std::string_view header_line = text_.empty() ? std::string_view() : line_at(text_, 0, next);
    if (header_line.empty())
      throw InputError(file_ + ": empty, expected a header line of column names");
    const std::size_t columns = count_cells(header_line);
    for (std::size_t i = 0; i < columns; ++i)
      if (const std::string name(nth_cell(header_line, i)); !columns_.emplace(name, i).second)
        throw InputError(file_ + ": line 1: column '" + printable(name) + "' appears twice");
    std::size_t number = 1;
    while (next < text_.size())
      {
        ++number;
        const std::size_t begin = next;
        const std::string_view line = line_at(text_, begin, next);
        if (line.empty())
          continue;
        const std::size_t cells = count_cells(line);
        if (cells != columns)
          throw InputError(file_ + ": line " + std::to_string(number) + ": " + std::to_string(cells) +
                           " values, expected " + std::to_string(columns) +
                           " (one per column of the header)");
        row_begin_.push_back(begin);
        row_line_.push_back(number);
      }
  }

  std::string_view CsvTable::cell(const std::size_t row, const std::size_t column) const
  {
    std::size_t next = 0;
    return nth_cell(line_at(text_, row_begin_.at(row), next), column); // parse() checked the count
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

  std::string CsvTable::text(const std::size_t row, const std::string &name) const
  {
    return std::string(cell(row, column(name)));
  }

  namespace
  {
    /// A cell as a NUL-terminated string for strtod and strtoull: on the
    /// stack when it is short (every number a writer of this project
    /// writes), so that reading a large table allocates nothing per cell.
    class TerminatedCell
    {
    public:
      explicit TerminatedCell(const std::string_view cell)
        : size_(cell.size())
      {
        if (cell.size() < sizeof buffer_)
          {
            std::memcpy(buffer_, cell.data(), cell.size());
            buffer_[cell.size()] = '\0';
          }
        else
          long_.assign(cell);
      }
      const char *c_str() const { return size_ < sizeof buffer_ ? buffer_ : long_.c_str(); }
      std::size_t size() const { return size_; }
      bool empty() const { return size_ == 0; }
      std::string str() const { return std::string(c_str(), size_); }

    private:
      std::size_t size_;
      char        buffer_[64];
      std::string long_;
    };
  } // namespace

  double CsvTable::number(const std::size_t row, const std::string &name) const
  {
    const TerminatedCell cell(this->cell(row, column(name)));
    char              *end  = nullptr;
    errno                   = 0;
    const double value      = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(value))
      throw InputError(file_ + ": line " + std::to_string(line(row)) + ", column " + name +
                       ": '" + printable(cell.str()) + "' is not a finite number");
    return value;
  }

  std::uint64_t CsvTable::unsigned_integer(const std::size_t row, const std::string &name) const
  {
    const TerminatedCell cell(this->cell(row, column(name)));
    char              *end  = nullptr;
    errno                   = 0;
    const auto value        = std::strtoull(cell.c_str(), &end, 10);
    if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || cell.c_str()[0] == '-')
      throw InputError(file_ + ": line " + std::to_string(line(row)) + ", column " + name +
                       ": '" + printable(cell.str()) + "' is not a non-negative integer");
    return value;
  }
} // namespace swellcheck::rundir
