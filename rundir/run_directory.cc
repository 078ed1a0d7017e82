#include "rundir/run_directory.h"

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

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

  void write_file_atomically(const std::filesystem::path                &path,
                             const std::function<void(std::ostream &)> &write)
  {
    namespace fs = std::filesystem;
    if (path.has_parent_path())
      fs::create_directories(path.parent_path());
    const fs::path temporary = temporary_name(path);
    InFlight       guard(temporary);
    try
      {
        {
          std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
          if (!out)
            throw std::runtime_error(temporary.string() + ": cannot be opened for writing");
          write(out);
          out.flush();
          if (!out)
            throw std::runtime_error(path.string() + ": writing failed");
        }
        fs::rename(temporary, path);
      }
    catch (...)
      {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
      }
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

  void RunDirectory::invalidate_summary() const
  {
    std::filesystem::remove(path("summary.json"));
  }
} // namespace swellcheck::rundir
