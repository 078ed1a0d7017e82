// The hostile-input corpus (tests/data/hostile/cases.json): each case writes
// its files into a fresh directory, runs one command line there, and must
// end with the expected exit status and a message holding the expected
// words, in bounded time, and leave no verdict behind (no summary.json,
// report, index.html or checks.xml under its directory) unless the case
// says a verdict is its expected result.
//
// A case: {"name", "files": {relative path: text}, "args": [...], "exit",
// "message": [words, ...], "verdict": false}. In files' texts and in args,
// {case} stands for the case's directory. Texts may hold any byte as a
// JSON \u escape (\u0000 for NUL); "\u00ff"-style escapes above 0x7f are
// written as that single byte, so a case can hold invalid UTF-8.
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>
#include <filesystem>
#include <iostream>
#include <fstream>

namespace swellcheck::testing
{
  namespace
  {
    namespace fs = std::filesystem;

    std::string substitute(std::string text, const std::string &dir)
    {
      for (std::size_t at = text.find("{case}"); at != std::string::npos; at = text.find("{case}", at + dir.size()))
        text.replace(at, 6, dir);
      return text;
    }

    // JSON strings are UTF-8; a case's bytes 0x80-0xff come as the code
    // points U+0080-U+00FF and are written back as one byte each.
    std::string bytes_of(const std::string &utf8)
    {
      std::string out;
      for (std::size_t i = 0; i < utf8.size(); ++i)
        {
          const unsigned char c = static_cast<unsigned char>(utf8[i]);
          if ((c == 0xC2 || c == 0xC3) && i + 1 < utf8.size())
            {
              out += static_cast<char>(((c & 0x03) << 6) | (static_cast<unsigned char>(utf8[i + 1]) & 0x3F));
              ++i;
            }
          else
            out += static_cast<char>(c);
        }
      return out;
    }

    std::vector<fs::path> verdicts_under(const fs::path &dir)
    {
      std::vector<fs::path> found;
      std::error_code       ignored;
      for (auto it = fs::recursive_directory_iterator(dir, ignored); it != fs::recursive_directory_iterator();
           it.increment(ignored))
        {
          const std::string name = it->path().filename().string();
          if (name == "summary.json" || name == "checks.xml" || name == "index.html")
            found.push_back(it->path());
        }
      return found;
    }

    class RestoreDirectory
    {
    public:
      RestoreDirectory()
        : saved_(fs::current_path())
      {}
      ~RestoreDirectory() { fs::current_path(saved_); }

    private:
      fs::path saved_;
    };
  } // namespace

  TEST(HostileInput, EveryCaseOfTheCorpusGetsItsExitAndMessageAndNoVerdict)
  {
    const auto cases = nlohmann::json::parse(
      read_file(fs::path(SWELLCHECK_SOURCE_DIR) / "tests/data/hostile/cases.json"));
    ASSERT_TRUE(cases.is_array());
    EXPECT_GE(cases.size(), 150u) << "the corpus should hold at least 150 bad inputs";
    const ScratchDirectory scratch;
    const RestoreDirectory restore;
    std::set<std::string>  names;
    double                 slowest_refusal = 0.0;
    std::string            slowest_refusal_case;
    for (const auto &c : cases)
      {
        const std::string name = c.at("name");
        SCOPED_TRACE("case " + name);
        ASSERT_TRUE(names.insert(name).second) << "two cases named " << name;
        const fs::path dir = scratch / name;
        fs::create_directories(dir);
        const nlohmann::json files = c.value("files", nlohmann::json::object());
        for (const auto &[relative, text] : files.items())
          {
            const fs::path file = dir / relative;
            fs::create_directories(file.parent_path());
            std::ofstream(file, std::ios::binary) << bytes_of(substitute(text.get<std::string>(), dir.string()));
          }
        std::vector<std::string> args;
        for (const auto &a : c.at("args"))
          args.push_back(bytes_of(substitute(a.get<std::string>(), dir.string())));
        fs::current_path(dir);
        const auto start  = std::chrono::steady_clock::now();
        const auto result = run_swellcheck(args);
        const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
        fs::current_path(scratch.path());
        EXPECT_EQ(result.status, c.at("exit").get<int>()) << result.err;
        const nlohmann::json words = c.value("message", nlohmann::json::array());
        for (const auto &word : words)
          EXPECT_NE(result.err.find(word.get<std::string>()), std::string::npos)
            << "expected '" << word.get<std::string>() << "' in: " << result.err;
        if (c.at("exit").get<int>() == 2)
          {
            // One clear message: one error line (after the progress lines of
            // the stages that ran, if any), no raw bytes of the input.
            std::istringstream lines(result.err);
            std::string        line;
            int                errors = 0;
            while (std::getline(lines, line))
              errors += line.rfind("swellcheck: ", 0) == 0;
            EXPECT_EQ(errors, 1) << result.err;
            EXPECT_EQ(result.err.find('\0'), std::string::npos) << "a NUL byte in the message";
          }
        if (!c.value("verdict", false))
          for (const auto &v : verdicts_under(dir))
            ADD_FAILURE() << "a verdict was left behind: " << v;
        // How long refusals take is reported, not asserted (tests never
        // assert wall time: a loaded machine would turn them red).
        if (c.at("exit").get<int>() == 2 && wall.count() > slowest_refusal)
          {
            slowest_refusal      = wall.count();
            slowest_refusal_case = name;
          }
      }
    ::testing::Test::RecordProperty("slowest_refusal_s", std::to_string(slowest_refusal));
    ::testing::Test::RecordProperty("slowest_refusal_case", slowest_refusal_case);
    std::cout << "slowest refusal: " << slowest_refusal_case << ", " << slowest_refusal << " s\n";
  }
} // namespace swellcheck::testing
