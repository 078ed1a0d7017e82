// Run directories: a file appears only once complete; a failed or
// interrupted write leaves neither the file nor its temporary behind.
#include "rundir/errors.h"
#include "pipeline/pipeline.h"
#include "rundir/run_directory.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace swellcheck::rundir
{
  using testing::read_file;
  using testing::ScratchDirectory;

  namespace
  {
    std::size_t count_files(const std::filesystem::path &dir)
    {
      std::size_t n = 0;
      for ([[maybe_unused]] const auto &entry : std::filesystem::recursive_directory_iterator(dir))
        ++n;
      return n;
    }
  } // namespace

  TEST(RunDirectory, WritesCompleteFilesAndCreatesParents)
  {
    const ScratchDirectory dir;
    const RunDirectory     run(dir.path(), "scene");
    run.write_text("dem/series.csv", "t,R\n0,1\n");
    EXPECT_EQ(read_file(dir / "scene/dem/series.csv"), "t,R\n0,1\n");
    EXPECT_FALSE(std::filesystem::exists(temporary_name(dir / "scene/dem/series.csv")));
  }

  TEST(RunDirectory, AFailedWriteLeavesNothingAndKeepsTheOldFile)
  {
    const ScratchDirectory dir;
    const RunDirectory     run(dir.path(), "scene");
    run.write_text("summary.json", "{\"old\": true}");
    EXPECT_THROW(run.write("summary.json",
                           [](std::ostream &out) {
                             out << "{\"half\": ";
                             throw std::runtime_error("the writer failed half-way");
                           }),
                 std::runtime_error);
    EXPECT_EQ(read_file(dir / "scene/summary.json"), "{\"old\": true}");
    EXPECT_EQ(count_files(dir / "scene"), 1u); // no temporary left

    EXPECT_THROW(run.write("new.csv", [](std::ostream &) { throw std::runtime_error("no"); }),
                 std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(dir / "scene/new.csv"));
    EXPECT_EQ(count_files(dir / "scene"), 1u);
  }

  TEST(RunDirectory, AnInterruptedRunLeavesNoSummary)
  {
    const ScratchDirectory dir;
    const auto             summary = dir / "scene/summary.json";
    // A child process is interrupted (SIGINT) in the middle of writing the
    // summary, as a user's Ctrl-C would.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
      {
        const RunDirectory run(dir.path(), "scene");
        run.write("summary.json", [](std::ostream &out) {
          out << "{\"checks\": [" << std::flush;
          std::raise(SIGINT);
          out << "]}";
        });
        ::_exit(0); // not reached: SIGINT ends the child
      }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGINT);
    EXPECT_FALSE(std::filesystem::exists(summary));
    EXPECT_FALSE(std::filesystem::exists(summary.string() + ".tmp." + std::to_string(child)));
    EXPECT_EQ(count_files(dir / "scene"), 0u);
  }

  TEST(RunDirectory, StartingAStageRemovesAStaleSummaryAndWritesUsedPrm)
  {
    const ScratchDirectory dir;
    const RunDirectory     earlier(dir.path(), "small-swelling");
    earlier.write_text("summary.json", "{\"verdict\": \"from an earlier run\"}");
    std::ostringstream log;
    const pipeline::SceneRun     run = pipeline::begin_scene_run("small-swelling", dir.path(), log);
    EXPECT_FALSE(std::filesystem::exists(dir / "small-swelling/summary.json"));
    const std::string used = read_file(dir / "small-swelling/used.prm");
    EXPECT_NE(used.find("set particles = 300"), std::string::npos);
    EXPECT_EQ(run.directory.root(), dir / "small-swelling");
  }

  TEST(RunDirectory, CompareNeedsARunDirectory)
  {
    const ScratchDirectory dir;
    EXPECT_THROW(pipeline::scene_directories(dir / "absent"), InputError);
    EXPECT_THROW(pipeline::scene_directories(dir.path()), InputError);
    RunDirectory(dir.path(), "b").write_text("used.prm", "");
    RunDirectory(dir.path(), "a").write_text("used.prm", "");
    EXPECT_EQ(pipeline::scene_directories(dir.path()),
              (std::vector<std::filesystem::path>{dir / "a", dir / "b"}));
    EXPECT_EQ(pipeline::scene_directories(dir / "a"), (std::vector<std::filesystem::path>{dir / "a"}));
  }
} // namespace swellcheck::rundir

#include "rundir/csv_reader.h"
#include "rundir/dem_files.h"

namespace swellcheck::rundir
{
  namespace
  {
    dem::Snapshot small_snapshot(const double time)
    {
      dem::Snapshot s;
      s.time      = time;
      s.step      = std::uint64_t(10 * time);
      s.radius    = 5.0;
      s.particles = {{1, 2}, {0.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
      s.contacts  = {{1, 2, true, 0.1, 0.0, 0.0, -0.9, 0.0, 0.1, 0.5, 0.0, 1.0, 0.0}};
      return s;
    }

    std::vector<std::string> files_under(const std::filesystem::path &dir)
    {
      std::vector<std::string> files;
      for (const auto &entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
          files.push_back(std::filesystem::relative(entry.path(), dir).string());
      std::sort(files.begin(), files.end());
      return files;
    }
  } // namespace

  TEST(SnapshotFiles, StreamedSnapshotsAreListedInOrderWithTheirFilesAndNoTemporaryIsLeft)
  {
    dem::RunResult result;
    result.final_state = small_snapshot(1.5);
    const std::vector<dem::Snapshot> streamed_snapshots = {small_snapshot(0.0), small_snapshot(1.0)};
    const ScratchDirectory dir;
    {
      const RunDirectory run(dir.path(), "s");
      SnapshotFiles      streamed(run, true);
      for (const auto &snapshot : streamed_snapshots)
        streamed.add(snapshot);
      write_dem_results(run, result, streamed);
    }
    const auto names = files_under(dir.path());
    EXPECT_EQ(names.size(), 2u + 1u + 3u * 4u + 2u) << ::testing::PrintToString(names); // series, breaks;
    // index; 3 x (2 CSV + 2 VTU); 2 PVD: every temporary renamed
    const auto dem = dir.path() / "s" / "dem";
    const CsvTable index = CsvTable::read(dem / "snapshots.csv");
    ASSERT_EQ(index.rows(), 3u);
    const std::vector<dem::Snapshot> expected = {streamed_snapshots[0], streamed_snapshots[1], result.final_state};
    for (std::size_t k = 0; k < 3; ++k)
      {
        EXPECT_EQ(index.number(k, "t"), expected[k].time);
        EXPECT_EQ(index.text(k, "particles"), "snapshots/" + snapshot_file(k, "particles", "csv"));
        std::ostringstream particles, contacts;
        write_snapshot_particles(particles, expected[k]);
        write_snapshot_contacts(contacts, expected[k]);
        EXPECT_EQ(read_file(dem / index.text(k, "particles")), particles.str()) << k;
        EXPECT_EQ(read_file(dem / index.text(k, "contacts")), contacts.str()) << k;
      }
  }

  TEST(SnapshotFiles, ARunThatEndsWithoutCommitLeavesNoSnapshotFile)
  {
    const ScratchDirectory dir;
    {
      const RunDirectory run(dir.path(), "s");
      SnapshotFiles      streamed(run, true);
      streamed.add(small_snapshot(0.0));
      streamed.add(small_snapshot(1.0));
      // The run throws here (a numerical instability, say): no commit.
    }
    EXPECT_TRUE(files_under(dir.path()).empty());
  }
} // namespace swellcheck::rundir
