#include "pipeline/scene_text.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace swellcheck::pipeline
{
  namespace
  {
    namespace fs = std::filesystem;
    using rundir::InputError;

    constexpr unsigned deepest_include = 8;

    std::string trim(const std::string &s)
    {
      const auto begin = s.find_first_not_of(" \t");
      if (begin == std::string::npos)
        return "";
      return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
    }

    std::string lower(std::string s)
    {
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
      return s;
    }

    // Text only: tabs, line ends, printable bytes and valid UTF-8; the line
    // of the first other byte.
    void require_text(const std::string &text, const std::string &file)
    {
      {
        std::istringstream lines(text);
        std::string        one;
        unsigned           number = 0;
        while (std::getline(lines, one))
          {
            ++number;
            std::string stripped = one;
            stripped.erase(std::remove_if(stripped.begin(), stripped.end(),
                                          [](const char c) { return c == '\t' || c == '\r' || (static_cast<unsigned char>(c) < 0x20) || c == 0x7f; }),
                           stripped.end());
            if (rundir::printable(stripped, std::string::npos) != stripped)
              throw InputError(file + ": line " + std::to_string(number) +
                               " is not valid UTF-8 text (" + rundir::printable(one, 60) +
                               "): save the file as UTF-8");
          }
      }
      unsigned line = 1;
      for (const char ch : text)
        {
          const unsigned char c = static_cast<unsigned char>(ch);
          if (c == '\n')
            ++line;
          else if (c < 0x20 && c != '\t' && c != '\r')
            {
              char code[8];
              std::snprintf(code, sizeof code, "0x%02x", c);
              throw InputError(file + ": line " + std::to_string(line) + " holds the byte " + code +
                               (c == 0 ? " (NUL)" : "") +
                               ": a scene file is text (is this a binary file?)");
            }
          else if (c == 0x7f)
            throw InputError(file + ": line " + std::to_string(line) +
                             " holds the byte 0x7f: a scene file is text (is this a binary file?)");
        }
    }

    void expand(const fs::path &file, const std::string &shown, std::vector<fs::path> &stack,
                ExpandedPrm &out)
    {
      std::error_code error;
      const fs::path  canonical = fs::weakly_canonical(fs::absolute(file), error);
      const fs::path  key       = error ? file : canonical;
      if (std::find(stack.begin(), stack.end(), key) != stack.end())
        {
          std::string chain;
          for (const auto &p : stack)
            chain += p.string() + " includes ";
          throw InputError(shown + ": include loop: " + chain + key.string());
        }
      if (stack.size() > deepest_include)
        throw InputError(shown + ": includes nested deeper than " + std::to_string(deepest_include) +
                         " files");
      stack.push_back(key);
      const std::string text = read_scene_text(file, shown);
      std::istringstream in(text);
      std::string        raw;
      unsigned           number = 0;
      std::vector<std::pair<std::string, unsigned>> sections; // name, line
      std::map<std::string, unsigned>   first_set; // "Section/key" -> line
      while (std::getline(in, raw))
        {
          ++number;
          // A trailing backslash continues a line (deal.II's rule); the
          // checks below read the first physical line, which names the key.
          const std::string line  = trim(raw.substr(0, raw.find('#')));
          const std::string first = lower(line.substr(0, line.find_first_of(" \t")));
          if (first == "include")
            {
              const std::string target = trim(line.substr(7));
              const std::string here   = shown + ": line " + std::to_string(number);
              if (target.empty())
                throw InputError(here + ": 'include' names no file");
              if (!fs::exists(target))
                throw InputError(here + ": include " + target +
                                 ": no such file (a path relative to the working directory, as "
                                 "deal.II reads it)");
              expand(target, target + " (included by " + here + ")", stack, out);
              continue;
            }
          if (first == "subsection")
            sections.push_back({trim(line.substr(10)), number});
          else if (first == "end")
            {
              if (sections.empty())
                throw InputError(shown + ": line " + std::to_string(number) +
                                 ": 'end' without an open subsection in this file");
              sections.pop_back();
            }
          else if (first == "set")
            {
              const auto        equals = line.find('=');
              const std::string name   = trim(line.substr(3, equals == std::string::npos ? std::string::npos : equals - 3));
              std::string       path;
              for (const auto &s : sections)
                path += s.first + "/";
              path += name;
              // deal.II takes {a|b} as a multiple value for its parameter
              // loops and checks no pattern on it: a value with a brace
              // would reach a stage unchecked.
              if (equals != std::string::npos && line.find_first_of("{}", equals) != std::string::npos)
                throw InputError(shown + ": line " + std::to_string(number) + ": " + path + " = '" +
                                 rundir::printable(trim(line.substr(equals + 1))) +
                                 "': braces are deal.II's multiple-value syntax, which a scene does not take");
              const auto [it, added] = first_set.emplace(path, number);
              if (!added)
                throw InputError(shown + ": line " + std::to_string(number) + ": " + path +
                                 " is set twice in this file (first at line " +
                                 std::to_string(it->second) + "); remove one (an included file's "
                                 "value may be set again, and the later one wins)");
            }
          out.text += raw + "\n";
          out.origins.push_back({shown, number});
        }
      if (!sections.empty())
        throw InputError(shown + ": line " + std::to_string(sections.back().second) + ": subsection " +
                         sections.back().first + " is not closed by 'end' in this file");
      stack.pop_back();
    }
  } // namespace

  std::string read_scene_text(const fs::path &file, const std::string &shown_name)
  {
    const std::string shown = shown_name.empty() ? file.string() : shown_name;
    std::error_code   error;
    if (!fs::is_regular_file(file, error))
      throw InputError(shown + ": not a regular file (a scene is a .prm or .json text file)");
    const auto size = fs::file_size(file, error);
    if (error)
      throw InputError(shown + ": cannot be read (" + error.message() + ")");
    if (size > largest_scene_file)
      throw InputError(shown + ": " + std::to_string(size) + " bytes; a scene file is at most " +
                       std::to_string(largest_scene_file) + " bytes (about 60 keys take a few KiB)");
    std::string text = rundir::read_text_file(file);
    if (text.rfind("\xEF\xBB\xBF", 0) == 0)
      text.erase(0, 3);
    // CRLF and old Mac CR line ends as LF.
    std::string lf;
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] != '\r')
        lf += text[i];
      else if (i + 1 >= text.size() || text[i + 1] != '\n')
        lf += '\n';
    require_text(lf, shown);
    return lf;
  }

  std::string ExpandedPrm::where(const unsigned line) const
  {
    if (line == 0 || line > origins.size())
      return origins.empty() ? std::string("scene") : origins.front().file;
    return origins[line - 1].file + ": line " + std::to_string(origins[line - 1].line);
  }

  ExpandedPrm expand_prm(const fs::path &file)
  {
    ExpandedPrm            out;
    std::vector<fs::path>  stack;
    expand(file, file.string(), stack, out);
    return out;
  }

  std::string read_json_scene_text(const fs::path &file)
  {
    const std::string text = read_scene_text(file);
    std::vector<std::set<std::string>> keys; // per open object
    std::string                        duplicate;
    const auto                         callback = [&](int, nlohmann::json::parse_event_t event,
                                  nlohmann::json &parsed) {
      using E = nlohmann::json::parse_event_t;
      if (event == E::object_start)
        keys.emplace_back();
      else if (event == E::object_end && !keys.empty())
        keys.pop_back();
      else if (event == E::key && !keys.empty() && duplicate.empty() &&
               !keys.back().insert(parsed.get<std::string>()).second)
        duplicate = parsed.get<std::string>();
      return true;
    };
    try
      {
        [[maybe_unused]] const auto whole = nlohmann::json::parse(text, callback);
      }
    catch (const nlohmann::json::parse_error &)
      {
        return text; // the scene parser says what is wrong
      }
    if (!duplicate.empty())
      throw InputError(file.string() + ": the key '" + duplicate +
                       "' appears twice in one object; remove one");
    return text;
  }

  void check_run_name(const std::string &name, const std::string &file)
  {
    const bool plain = !name.empty() && name.size() <= 100 && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](const unsigned char c) {
                         return std::isalnum(c) || c == '-' || c == '_' || c == '.';
                       });
    if (!plain)
      throw InputError(file + ": its name '" + name +
                       "' cannot name a run directory inside DIR (expected letters, digits, '-', "
                       "'_' and '.', not starting with '.', at most 100 characters); rename the file");
  }
} // namespace swellcheck::pipeline
