// `mpirun -n 2 swellcheck study ensemble` (studies/study_ranks.h) gives the
// serial study bit for bit: the same ensemble.csv and the same members'
// summaries (their timings aside), each member run by one rank. Runs the
// real binary under Debian's OpenMPI; skips where mpirun is missing.
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swellcheck::studies
{
  namespace
  {
    nlohmann::json without_timing(const std::filesystem::path &summary)
    {
      auto json = nlohmann::json::parse(testing::read_file(summary));
      json.erase("timing");
      return json;
    }
  } // namespace

  TEST(StudyRanks, TwoRanksGiveTheSerialEnsembleBitForBit)
  {
    if (testing::run_shell("command -v mpirun").status != 0)
      GTEST_SKIP() << "mpirun not installed (Debian: openmpi-bin)";
    const testing::ScratchDirectory dir;
    const std::string binary = std::string(SWELLCHECK_BINARY_DIR) + "/app/swellcheck";
    const std::string study  = " study ensemble --sizes 300 --threads 1 --out ";
    const testing::CommandResult serial = testing::run_shell(binary + study + (dir.path() / "serial").string());
    ASSERT_EQ(serial.status, 0) << serial.out;
    // Root may run mpirun only when it says so; two ranks on any machine.
    const testing::CommandResult ranks = testing::run_shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 "
                                  "--oversubscribe " + binary + study + (dir.path() / "ranks").string());
    ASSERT_EQ(ranks.status, 0) << ranks.out;
    EXPECT_NE(ranks.out.find("members over 2 MPI ranks"), std::string::npos) << ranks.out;
    const auto ensemble = [&](const char *run) {
      return testing::read_file(dir.path() / run / "study/ensemble/ensemble.csv");
    };
    EXPECT_EQ(ensemble("serial"), ensemble("ranks"));
    std::size_t members = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir.path() / "serial/study/ensemble/runs"))
      if (entry.is_directory())
        {
          ++members;
          const auto name = entry.path().filename();
          EXPECT_EQ(without_timing(entry.path() / "summary.json"),
                    without_timing(dir.path() / "ranks/study/ensemble/runs" / name / "summary.json"))
            << name;
        }
    EXPECT_EQ(members, 4u);
  }
} // namespace swellcheck::studies
