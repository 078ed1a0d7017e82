// The DEM contract (rundir/dem_contract.h, docs/dem-contract.md): the
// document lists every column the readers require; a directory swellcheck
// writes satisfies it; a missing column, file or a foreign contract version
// is refused with one message naming the file and what was expected; a
// foreign engine's name is read back.
#include "rundir/dem_contract.h"
#include "rundir/dem_files.h"
#include "rundir/errors.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace swellcheck::rundir
{
  using testing::read_file;
  using testing::ScratchDirectory;

  namespace
  {
    dem::Snapshot snapshot_at(const double time)
    {
      dem::Snapshot s;
      s.time      = time;
      s.radius    = 5.0;
      s.particles = {{1, 2}, {0.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
      s.contacts  = {{1, 2, true, 0.1, 0.0, 0.0, -0.9, 0.0, 0.1, 0.5, 0.0, 1.0, 0.0}};
      return s;
    }

    // A dem/ as swellcheck writes it, with run.json's contract keys.
    std::filesystem::path written_run(const ScratchDirectory &dir, const std::string &run_json)
    {
      dem::RunResult result;
      result.snapshots   = {snapshot_at(0.0)};
      result.final_state = snapshot_at(1.0);
      const RunDirectory run(dir.path(), "s");
      SnapshotFiles      snapshots(run, false);
      for (const auto &snapshot : result.snapshots)
        snapshots.add(snapshot);
      write_dem_results(run, result, snapshots);
      run.write_text("dem/run.json", run_json);
      return dir.path() / "s" / "dem";
    }

    const std::string swellcheck_run_json =
      R"({"engine": "swellcheck", "engine_version": "0.1.0", "dem_contract": 1})";

    std::string refusal(const std::filesystem::path &dem)
    {
      try
        {
          check_dem_directory(dem);
        }
      catch (const InputError &error)
        {
          return error.what();
        }
      return "";
    }

    void replace_in_file(const std::filesystem::path &file, const std::string &from, const std::string &to)
    {
      std::string text = read_file(file);
      text             = std::regex_replace(text, std::regex(from), to);
      std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    }
  } // namespace

  TEST(DemContract, TheDocumentListsEveryRequiredColumn)
  {
    const std::string doc = read_file(std::filesystem::path(SWELLCHECK_SOURCE_DIR) / "docs/dem-contract.md");
    EXPECT_NE(doc.find("version " + std::to_string(dem_contract_version)), std::string::npos);
    for (const auto &file : dem_contract_files())
      for (const auto &column : file.required)
        EXPECT_NE(doc.find("**`" + column + "`**"), std::string::npos)
          << file.name << ": column " << column << " is not in docs/dem-contract.md";
  }

  TEST(DemContract, ADirectorySwellcheckWritesSatisfiesIt)
  {
    const ScratchDirectory dir;
    const auto             dem    = written_run(dir, swellcheck_run_json);
    const DemEngine        engine = check_dem_directory(dem);
    EXPECT_EQ(engine.name, "swellcheck");
    EXPECT_EQ(engine.version, "0.1.0");
    EXPECT_EQ(engine.contract, 1);
  }

  TEST(DemContract, AnotherEnginesNameIsReadAndARunJsonWithoutTheKeysIsSwellchecks)
  {
    const ScratchDirectory a, b;
    EXPECT_EQ(check_dem_directory(written_run(a, R"({"engine": "yade", "engine_version": "2023.02a",
                                                    "dem_contract": 1})")).name,
              "yade");
    EXPECT_EQ(check_dem_directory(written_run(b, R"({"steps": 10})")).name, "swellcheck");
  }

  TEST(DemContract, AMissingColumnIsRefusedNamingTheFileAndTheColumn)
  {
    const ScratchDirectory dir;
    const auto             dem = written_run(dir, swellcheck_run_json);
    const auto contacts = dem / "snapshots" / snapshot_file(1, "contacts", "csv");
    replace_in_file(contacts, "branch_y", "branch_z");
    const std::string message = refusal(dem);
    EXPECT_NE(message.find(contacts.string()), std::string::npos) << message;
    EXPECT_NE(message.find("missing column(s) branch_y"), std::string::npos) << message;
    EXPECT_NE(message.find("dem-contract.md"), std::string::npos) << message;
  }

  TEST(DemContract, AMissingFileAnotherVersionOrABadKeyIsRefused)
  {
    {
      const ScratchDirectory dir;
      const auto             dem = written_run(dir, swellcheck_run_json);
      std::filesystem::remove(dem / "breaks.csv");
      EXPECT_NE(refusal(dem).find("breaks.csv: missing or unreadable"), std::string::npos) << refusal(dem);
    }
    {
      const ScratchDirectory dir;
      const auto dem = written_run(dir, R"({"engine": "x", "engine_version": "1", "dem_contract": 2})");
      EXPECT_NE(refusal(dem).find("written for DEM contract 2"), std::string::npos) << refusal(dem);
    }
    {
      const ScratchDirectory dir;
      const auto dem = written_run(dir, R"({"engine": 3})");
      EXPECT_NE(refusal(dem).find("key 'engine' must be a non-empty string"), std::string::npos) << refusal(dem);
    }
    {
      const ScratchDirectory dir;
      const auto             dem = written_run(dir, swellcheck_run_json);
      replace_in_file(dem / "snapshots.csv", "\n0,.*\n", "\n");
      replace_in_file(dem / "snapshots.csv", "\n1,.*\n", "\n");
      EXPECT_NE(refusal(dem).find("lists no snapshot"), std::string::npos) << refusal(dem);
    }
  }
} // namespace swellcheck::rundir
