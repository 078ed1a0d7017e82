#include "app/verify_side_by_side.h"

#include "rundir/errors.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>

extern char **environ;

namespace swellcheck::app
{
  namespace
  {
    struct Job
    {
      std::string scene;
      std::unique_ptr<std::FILE, int (*)(std::FILE *)> output{nullptr, std::fclose};
      pid_t pid = -1;
      bool  done = false;
      int   status = 0; ///< the child's exit status, or 1 if it did not exit
      std::string ending; ///< how it ended, if not by exit
    };

    std::string whole_file(std::FILE *file)
    {
      std::string text;
      std::rewind(file);
      char buffer[4096];
      std::size_t n;
      while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0)
        text.append(buffer, n);
      return text;
    }

    /// Starts `swellcheck verify ... -- SCENE` (this very program) with its
    /// standard output and error in an unnamed temporary file.
    void start(Job &job, const std::string &self, const std::vector<std::string> &arguments)
    {
      job.output.reset(std::tmpfile());
      if (!job.output)
        throw std::runtime_error("verify: no temporary file for the output of scene " + job.scene + ": " +
                                 std::strerror(errno));
      const int fd = fileno(job.output.get());
      // Not inherited by the other children (the dup2 below gives this one
      // its copy without the flag).
      ::fcntl(fd, F_SETFD, FD_CLOEXEC);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
      posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
      std::vector<char *> argv;
      for (const auto &a : arguments)
        argv.push_back(const_cast<char *>(a.c_str()));
      argv.push_back(nullptr);
      // /proc/self/exe itself: the binary this process runs, even if the
      // file of that name is replaced meanwhile (a rebuild).
      const int failed = posix_spawn(&job.pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      if (failed != 0)
        throw std::runtime_error("verify: could not start " + self + " for scene " + job.scene + ": " +
                                 std::strerror(failed));
    }
  } // namespace

  int run_verify_side_by_side(const std::vector<std::string> &scenes,
                              const std::filesystem::path    &out,
                              std::ostream                   &log,
                              const pipeline::VerifyOptions  &options,
                              unsigned                        jobs,
                              unsigned                        threads)
  {
    jobs = std::min<unsigned>(std::max(1u, jobs), unsigned(scenes.size()));
    // The children are this program: only the swellcheck executable can
    // start them (the command line run inside a test program cannot).
    std::error_code   error;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
    if (jobs <= 1 || error || std::filesystem::path(self).filename() != "swellcheck")
      return pipeline::run_verify(scenes, out, log, options);
    pipeline::check_verify_scenes(scenes, out);
    if (threads == 0)
      threads = std::max(1u, pipeline::available_cores() / jobs);
    log << "verify: " << scenes.size() << " scenes, " << jobs << " side by side (" << threads
        << " DEM thread" << (threads == 1 ? "" : "s") << " each); each scene's progress follows when it ends\n"
        << std::flush;

    std::vector<Job> all(scenes.size());
    // If this process fails while children run, they are stopped and reaped
    // before the error goes on: none is left writing into DIR.
    struct StopChildren
    {
      std::vector<Job> &jobs;
      bool              armed = true;
      ~StopChildren()
      {
        if (!armed)
          return;
        for (Job &job : jobs)
          if (job.pid > 0 && !job.done)
            {
              ::kill(job.pid, SIGTERM);
              int status = 0;
              while (::waitpid(job.pid, &status, 0) < 0 && errno == EINTR)
                {
                }
            }
      }
    } stop_children{all};
    std::size_t next = 0, running = 0, relayed = 0;
    while (relayed < all.size())
      {
        while (running < jobs && next < all.size())
          {
            Job &job = all[next];
            job.scene = scenes[next];
            std::vector<std::string> arguments = {
              self, "verify", "--out", out.string(), "--threads", std::to_string(threads),
              "--part", std::to_string(next + 1) + "/" + std::to_string(all.size())};
            if (options.require_reproduction)
              arguments.push_back("--require-reproduction");
            arguments.insert(arguments.end(), {"--engine", options.engine});
            for (const std::string &item : pipeline::scene_overrides())
              arguments.insert(arguments.end(), {"--set", item});
            arguments.insert(arguments.end(), {"--", job.scene}); // a scene may begin with '-'
            start(job, self, arguments);
            ++next;
            ++running;
          }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid < 0)
          {
            if (errno == EINTR)
              continue;
            throw std::runtime_error(std::string("verify: waiting for the scenes failed: ") + std::strerror(errno));
          }
        const auto found =
          std::find_if(all.begin(), all.end(), [&](const Job &j) { return j.pid == pid && !j.done; });
        if (found == all.end())
          continue; // not one of ours
        found->done = true;
        --running;
        if (WIFEXITED(status))
          found->status = WEXITSTATUS(status);
        else
          {
            found->status = rundir::exit_status::failure;
            found->ending = WIFSIGNALED(status) ? "ended by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                                    strsignal(WTERMSIG(status)) + ")"
                                                : "ended abnormally";
          }
        // In order: a scene's lines once every earlier scene's are out.
        while (relayed < all.size() && all[relayed].done)
          {
            Job &job = all[relayed];
            log << whole_file(job.output.get());
            job.output.reset(); // closed once relayed
            if (!job.ending.empty())
              log << "swellcheck: failed: scene " << job.scene << ": its run " << job.ending << '\n';
            log << std::flush;
            ++relayed;
          }
      }
    stop_children.armed = false;

    if (options.write_index)
      pipeline::write_verify_index(out);
    // The worst of the children's statuses, any other code counting as a failure.
    namespace status = rundir::exit_status;
    const std::vector<int> worst_first = {status::bad_input, status::not_built_yet, status::failure};
    for (const int code : worst_first)
      if (std::any_of(all.begin(), all.end(), [&](const Job &job) {
            return code == status::failure ? job.status != status::success : job.status == code;
          }))
        return code;
    return status::success;
  }
} // namespace swellcheck::app
