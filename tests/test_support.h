// Helpers of the reports tests: a scratch directory and a way to run the
// command line and keep what it printed.
#pragma once

#include "app/command_line.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace swellcheck::testing
{
  /// A fresh directory, removed when the test ends.
  class ScratchDirectory
  {
  public:
    ScratchDirectory()
    {
      const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
      path_ = std::filesystem::temp_directory_path() /
              ("swellcheck-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
               std::to_string(::getpid()));
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
    }
    ~ScratchDirectory() { std::filesystem::remove_all(path_); }
    const std::filesystem::path &path() const { return path_; }
    std::filesystem::path        operator/(const std::string &name) const { return path_ / name; }

    std::filesystem::path write(const std::string &name, const std::string &text) const
    {
      std::ofstream(path_ / name) << text;
      return path_ / name;
    }

  private:
    std::filesystem::path path_;
  };

  struct CommandResult
  {
    int         status = -1;
    std::string out;
    std::string err;
  };

  /// Runs `swellcheck ARGS...` in this process.
  inline CommandResult run_swellcheck(const std::vector<std::string> &arguments)
  {
    std::vector<const char *> argv{"swellcheck"};
    for (const auto &argument : arguments)
      argv.push_back(argument.c_str());
    std::ostringstream out, err;
    CommandResult      result;
    result.status = app::run_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
    result.out    = out.str();
    result.err    = err.str();
    return result;
  }

  /// Runs a shell command (another process: the real binary, mpirun),
  /// standard output and error together in `out`.
  inline CommandResult run_shell(const std::string &command)
  {
    CommandResult result;
    std::FILE *pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe)
      return result;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
      result.out.append(buffer, n);
    const int status = ::pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
  }

  inline std::string read_file(const std::filesystem::path &path)
  {
    std::ifstream      in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
} // namespace swellcheck::testing
