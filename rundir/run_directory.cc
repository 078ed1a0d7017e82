#include "rundir/run_directory.h"

#include "rundir/errors.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include <signal.h>
#include <unistd.h>
#include <vector>

namespace swellcheck::rundir
{
  namespace
  {
    // Temporary files being written, for the signal handler: fixed storage,
    // since a handler may only touch what needs no allocation.
    constexpr std::size_t slot_count  = 16;
    constexpr std::size_t path_length = 4096;
    std::array<std::array<char, path_length>, slot_count> in_flight_paths{};
    std::array<std::atomic<bool>, slot_count>             in_flight_used{};
    std::mutex                                            slot_mutex;
    std::once_flag                                        handlers_installed;

    extern "C" void remove_temporaries_and_exit(const int signal_number)
    {
      for (std::size_t i = 0; i < slot_count; ++i)
        if (in_flight_used[i].load())
          ::unlink(in_flight_paths[i].data());
      std::signal(signal_number, SIG_DFL);
      std::raise(signal_number);
    }

    void install_handlers()
    {
      for (const int signal_number : {SIGINT, SIGTERM, SIGHUP})
        {
          const auto previous = std::signal(signal_number, remove_temporaries_and_exit);
          if (previous == SIG_IGN)
            std::signal(signal_number, SIG_IGN); // keep what the parent asked
        }
    }

    // Registers a temporary file for removal on a signal while it lives.
    class InFlight
    {
    public:
      explicit InFlight(const std::filesystem::path &path)
      {
        std::call_once(handlers_installed, install_handlers);
        const std::string text = path.string();
        if (text.size() >= path_length)
          return;
        std::lock_guard<std::mutex> lock(slot_mutex);
        for (std::size_t i = 0; i < slot_count; ++i)
          if (!in_flight_used[i].load())
            {
              std::memcpy(in_flight_paths[i].data(), text.c_str(), text.size() + 1);
              in_flight_used[i].store(true);
              slot_ = static_cast<int>(i);
              return;
            }
      }
      ~InFlight()
      {
        if (slot_ >= 0)
          in_flight_used[slot_].store(false);
      }
      InFlight(const InFlight &)            = delete;
      InFlight &operator=(const InFlight &) = delete;

    private:
      int slot_ = -1;
    };
  } // namespace

  std::filesystem::path temporary_name(const std::filesystem::path &path)
  {
    auto name = path;
    name += ".tmp." + std::to_string(::getpid());
    return name;
  }

  std::filesystem::path write_staged_file(const std::filesystem::path                &path,
                                          const std::function<void(std::ostream &)> &write)
  {
    namespace fs = std::filesystem;
    if (path.has_parent_path())
      fs::create_directories(path.parent_path());
    const fs::path temporary = temporary_name(path);
    InFlight       guard(temporary);
    try
      {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
          throw std::runtime_error(temporary.string() + ": cannot be opened for writing");
        write(out);
        out.flush();
        if (!out)
          throw std::runtime_error(path.string() + ": writing failed");
      }
    catch (...)
      {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
      }
    return temporary;
  }

  void write_file_atomically(const std::filesystem::path                &path,
                             const std::function<void(std::ostream &)> &write)
  {
    namespace fs = std::filesystem;
    const fs::path temporary = write_staged_file(path, write);
    try
      {
        fs::rename(temporary, path);
      }
    catch (...)
      {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
      }
  }

  void require_writable_directory(const std::filesystem::path &dir, const std::string &option)
  {
    namespace fs = std::filesystem;
    const auto refuse = [&](const std::string &why) {
      throw InputError(option + " " + dir.string() + ": " + why + " (expected a directory swellcheck may write in)");
    };
    if (dir.empty())
      throw InputError(option + " is empty (expected a directory swellcheck may write in)");
    std::error_code error;
    if (fs::exists(dir, error) && !fs::is_directory(dir, error))
      refuse("exists and is not a directory");
    fs::create_directories(dir, error);
    if (error)
      refuse("cannot be made: " + error.message());
    const fs::path probe = dir / (".swellcheck-probe." + std::to_string(::getpid()));
    {
      std::ofstream out(probe, std::ios::binary | std::ios::trunc);
      out << "probe";
      out.flush();
      if (!out)
        {
          fs::remove(probe, error);
          refuse("cannot be written in");
        }
    }
    fs::remove(probe, error);
  }

  RunDirectory::RunDirectory(const std::filesystem::path &out, const std::string &scene)
    : root_(out / scene)
  {}

  void RunDirectory::write(const std::string                         &relative,
                           const std::function<void(std::ostream &)> &write) const
  {
    write_file_atomically(path(relative), write);
  }

  void RunDirectory::write_text(const std::string &relative, const std::string &text) const
  {
    write(relative, [&text](std::ostream &out) { out << text; });
  }

  namespace
  {
    bool holds(const std::filesystem::path &file, const std::string &tag)
    {
      std::ifstream in(file, std::ios::binary);
      std::string   head(4096, '\0');
      in.read(head.data(), std::streamsize(head.size()));
      head.resize(std::size_t(in.gcount()));
      return head.find(tag) != std::string::npos;
    }

    // name.tmp.PID of a process that is gone (not this one, not a live one).
    bool orphaned_temporary(const std::filesystem::path &file)
    {
      const std::string name = file.filename().string();
      const auto        at   = name.rfind(".tmp.");
      if (at == std::string::npos || at + 5 >= name.size())
        return false;
      const std::string digits = name.substr(at + 5);
      if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return false;
      const pid_t pid = pid_t(std::stol(digits));
      return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
    }
  } // namespace

  void RunDirectory::invalidate_verdicts() const
  {
    namespace fs = std::filesystem;
    std::error_code ignored;
    fs::remove(path("summary.json"));
    fs::remove(path("report/index.html"));
    fs::remove(path("engines.json")); // the side by side of another engine's run
    const fs::path dir = root_.parent_path().empty() ? fs::path(".") : root_.parent_path();
    if (fs::is_regular_file(dir / "index.html", ignored) && holds(dir / "index.html", html_generator_tag))
      fs::remove(dir / "index.html");
    if (fs::is_regular_file(dir / "checks.xml", ignored) && holds(dir / "checks.xml", junit_suites_tag))
      fs::remove(dir / "checks.xml");
    std::vector<fs::path> orphans;
    if (fs::is_directory(dir, ignored))
      for (const auto &entry : fs::directory_iterator(dir, ignored))
        if (entry.is_regular_file(ignored) && orphaned_temporary(entry.path()))
          orphans.push_back(entry.path());
    if (fs::is_directory(root_, ignored))
      for (auto it = fs::recursive_directory_iterator(root_, ignored); it != fs::recursive_directory_iterator();
           it.increment(ignored))
        if (it->is_regular_file(ignored) && orphaned_temporary(it->path()))
          orphans.push_back(it->path());
    for (const auto &orphan : orphans)
      fs::remove(orphan, ignored);
  }
} // namespace swellcheck::rundir
