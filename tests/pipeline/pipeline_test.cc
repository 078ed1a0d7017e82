// The pipeline on the small-swelling scene (300 disks, a few seconds):
// sample, dem, continuum and compare from the command line, the run
// directory they leave, and the verdict they reach.
#include "rundir/errors.h"

#include "tests/test_support.h"
#include "rundir/csv_reader.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace swellcheck::pipeline
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Pipeline, SmallSwellingRunsAndItsChecksPass)
  {
    const ScratchDirectory dir;
    const std::string      out = dir.path().string();
    for (const auto *stage : {"dem", "continuum"})
      {
        const auto result = run_swellcheck({stage, "small-swelling", "--out", out});
        ASSERT_EQ(result.status, rundir::exit_status::success) << stage << ": " << result.err;
      }
    const auto run = dir / "small-swelling";
    for (const auto *file : {"used.prm", "sample/particles.csv", "sample/bonds.csv",
                             "sample/sample.json", "dem/series.csv", "dem/breaks.csv",
                             "dem/snapshots.csv", "dem/particles.pvd", "dem/contacts.pvd",
                             "dem/run.json", "dem/elastic_test.json", "continuum/profiles.csv",
                             "continuum/radius.csv", "continuum/findings.json"})
      EXPECT_TRUE(std::filesystem::is_regular_file(run / file)) << file;
    EXPECT_FALSE(std::filesystem::exists(run / "summary.json"));

    const auto compare = run_swellcheck({"compare", run.string()});
    EXPECT_EQ(compare.status, rundir::exit_status::success) << compare.err;
    // The continuum curves the fits used, which the report draws.
    const rundir::CsvTable models = rundir::CsvTable::read(run / "compare/models.csv");
    models.require_columns({"model", "t", "r_over_R", "sigma_rr", "sigma_tt"});
    EXPECT_GT(models.rows(), 0u);
    const auto s = nlohmann::json::parse(read_file(run / "summary.json"));
    EXPECT_EQ(s.at("scene"), "small-swelling");
    for (const auto *key : {"n_particles", "solid_fraction", "coordination", "R0"})
      EXPECT_TRUE(s.at("sample").contains(key)) << key;
    EXPECT_EQ(s.at("sample").at("n_particles"), 300);
    const auto &fit = s.at("fit");
    EXPECT_EQ(fit.at("E_ci95").size(), 2u);
    EXPECT_LT(fit.at("E_ci95")[0].get<double>(), fit.at("E").get<double>());
    EXPECT_GT(fit.at("E_ci95")[1].get<double>(), fit.at("E").get<double>());
    // Eq. 8's amplitude is twice the rate solution's at first order, so the
    // E fitted against it is half (to O(alpha t) ~ 1e-3, plus the different
    // weighting of the two shapes in the fit: 2%).
    EXPECT_NEAR(fit.at("E_paper").get<double>() / fit.at("E").get<double>(), 0.5, 0.01);
    EXPECT_GT(fit.at("E_independent").get<double>(), 0.0);
    ASSERT_GE(s.at("checks").size(), 8u);
    for (const auto &check : s.at("checks"))
      {
        for (const auto *key : {"name", "value", "reference", "tolerance", "pass"})
          EXPECT_TRUE(check.contains(key)) << key;
        // Every check that applies passes; the others (the uniform and
        // single-particle fields') are listed with the reason.
        EXPECT_FALSE(check.value("advisory", false)) << check.dump();
        if (check.value("applicable", true))
          EXPECT_TRUE(check.at("pass").get<bool>()) << check.dump();
        else
          EXPECT_FALSE(check.value("reason", "").empty()) << check.dump();
      }
    EXPECT_EQ(s.at("verdict"), "pass");
    for (const auto *key : {"sigma_y", "sigma_th", "ratio", "force_ratio", "force_ratio_sample"})
      EXPECT_GT(s.at("strength").at(key).get<double>(), 0.0) << key;
    // The failure zone's mean tension is at most its strongest, and the
    // ratio set against the paper's 5 is theirs.
    const auto &zone = s.at("strength").at("failure_zone");
    EXPECT_GT(zone.at("tensile_bonds").get<int>(), 5);
    EXPECT_LE(zone.at("mean_tensile_force").get<double>(), zone.at("strongest_tensile_force").get<double>());
    EXPECT_DOUBLE_EQ(s.at("strength").at("force_ratio").get<double>(),
                     zone.at("strongest_tensile_force").get<double>() / zone.at("mean_tensile_force").get<double>());
    EXPECT_EQ(s.at("crack").at("initiation"), "center");
    // The main crack starts in the centre and its breaks are at most all
    // the breaks; the first break's cluster is the run's first.
    const auto &crack = s.at("crack");
    EXPECT_LE(crack.at("main_crack").at("first_r_over_R").get<double>(), 0.3);
    EXPECT_LE(crack.at("main_crack").at("breaks").get<int>(), crack.at("breaks").get<int>());
    EXPECT_DOUBLE_EQ(crack.at("first_cluster").at("first_t").get<double>(),
                     crack.at("initiation_time").get<double>());
    EXPECT_GT(s.at("timing").at("wall_s").get<double>(), 0.0);
  }

  TEST(Pipeline, AnUnstableTimeStepIsRefusedAndWritesNoResults)
  {
    const ScratchDirectory dir;
    const auto scene = dir.write("fast.prm", "subsection Sample\n  set particles = 300\nend\n"
                                             "subsection Integration\n  set time step fraction = 1.5\nend\n");
    const auto result = run_swellcheck({"dem", scene.string(), "--out", dir.path().string()});
    EXPECT_EQ(result.status, rundir::exit_status::bad_input) << result.err;
    EXPECT_NE(result.err.find("time step fraction"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "fast/dem"));
  }

  TEST(Pipeline, TheSingleParticleChecksAndReportUseTheDemsChoiceOfParticle)
  {
    // The DEM chooses the swelling particle (Loading/particle, or the one
    // nearest the centre) and records its id in dem/run.json; compare and
    // report take it from there instead of choosing again.
    const ScratchDirectory dir;
    const auto scene = dir.write(
      "chosen.prm",
      "subsection Sample\n  set particles = 300\nend\n"
      "subsection Loading\n  set swelling field = single-particle\n  set swelling rate = 1e-4\n"
      "  set particle = 7\nend\n"
      "subsection Integration\n  set end condition = end time\n  set end time = 20\nend\n"
      "subsection Continuum\n  set end time = 20\nend\n");
    const auto result = run_swellcheck({"verify", scene.string(), "--out", dir.path().string()});
    ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
    const auto run     = dir / "chosen";
    const auto dem_run = nlohmann::json::parse(read_file(run / "dem/run.json"));
    EXPECT_EQ(dem_run.at("swelling_particle").get<std::uint64_t>(), 7u);
    const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
    EXPECT_EQ(summary.at("swelling_particle").get<std::uint64_t>(), 7u);
    EXPECT_TRUE(std::filesystem::is_regular_file(run / "report/index.html"));

    // A run directory without the DEM's record: one message naming the file
    // and the key, exit 2, and no verdict left standing (compare removes the
    // earlier summary.json when it starts: run_directory.h).
    auto stripped = dem_run;
    stripped.erase("swelling_particle");
    dir.write("chosen/dem/run.json", stripped.dump(2));
    const auto compare = run_swellcheck({"compare", run.string()});
    EXPECT_EQ(compare.status, rundir::exit_status::bad_input) << compare.err;
    EXPECT_NE(compare.err.find("dem/run.json"), std::string::npos) << compare.err;
    EXPECT_NE(compare.err.find("swelling_particle"), std::string::npos) << compare.err;
    EXPECT_FALSE(std::filesystem::exists(run / "summary.json"));
  }
} // namespace swellcheck::pipeline

#include "dem/lattice_sample.h"
#include "rundir/run_directory.h"
#include "rundir/sample_files.h"

#include <fstream>

namespace swellcheck::pipeline
{
  TEST(Pipeline, ASampleWithoutPreparationStatisticsRunsAndABadSampleJsonIsRefusedByName)
  {
    // A sample not written by `prepare` (here a lattice; another program's
    // in general) has no preparation statistics in sample.json: the DEM
    // stage computes them and says so (it had stopped on a JSON exception
    // after copying the sample).
    const ScratchDirectory dir;
    dem::SampleParameters  parameters;
    parameters.particles = 300;
    const rundir::RunDirectory lattice(dir.path(), "lattice");
    rundir::write_sample_directory(lattice, dem::make_bonded_triangular_lattice(parameters), parameters,
                                   {{"procedure", "triangular lattice"}});
    const auto scene = dir / "lattice.prm";
    std::ofstream(scene) << "subsection Sample\n  set particles = 300\n  set directory = "
                         << (dir / "lattice" / "sample").string()
                         << "\nend\nsubsection Integration\n  set end condition = end time\n"
                            "  set end time = 5\nend\n";
    const auto out = (dir / "runs").string();
    const auto dem = run_swellcheck({"dem", scene.string(), "--out", out});
    ASSERT_EQ(dem.status, rundir::exit_status::success) << dem.err;
    EXPECT_NE((dem.out + dem.err).find("statistics sample.json lacks computed from the sample"), std::string::npos)
      << dem.out << dem.err;

    // compare reads R0 of sample.json: without it, one message naming the
    // file and the key (it had been a JSON exception).
    const auto run         = dir / "runs" / "lattice";
    const auto sample_json = run / "sample/sample.json";
    auto       json        = nlohmann::json::parse(read_file(sample_json));
    json.erase("R0");
    std::ofstream(sample_json, std::ios::trunc) << json.dump();
    const auto compare = run_swellcheck({"compare", run.string()});
    EXPECT_EQ(compare.status, rundir::exit_status::bad_input);
    EXPECT_NE(compare.err.find("sample.json: key 'R0' missing"), std::string::npos) << compare.err;
  }
} // namespace swellcheck::pipeline

namespace swellcheck::pipeline
{
  TEST(Pipeline, ARunWithoutAnElasticTestGetsSwellchecksFromItsSample)
  {
    // Another engine need not write dem/elastic_test.json (docs/dem-contract.md):
    // compare computes it from sample/ and the scene's law, the same numbers
    // swellcheck's DEM stage writes.
    const ScratchDirectory dir;
    const std::string      out = dir.path().string();
    ASSERT_EQ(run_swellcheck({"dem", "small-swelling", "--out", out}).status, rundir::exit_status::success);
    const auto run     = dir / "small-swelling";
    const auto written = nlohmann::json::parse(read_file(run / "dem/elastic_test.json"));
    std::filesystem::remove(run / "dem/elastic_test.json");
    const auto compare = run_swellcheck({"compare", run.string()});
    EXPECT_NE(compare.status, rundir::exit_status::bad_input) << compare.err;
    EXPECT_NE((compare.out + compare.err).find("dem/elastic_test.json not written by the DEM engine"),
              std::string::npos)
      << compare.out << compare.err;
    auto computed = nlohmann::json::parse(read_file(run / "dem/elastic_test.json"));
    EXPECT_EQ(computed.at("youngs"), written.at("youngs"));
    EXPECT_EQ(computed.at("poisson"), written.at("poisson"));
    EXPECT_EQ(computed.at("written_by"), "compare");
    EXPECT_EQ(written.at("written_by"), "dem");

    // compare's own elastic test is not trusted on a rerun (the sample or
    // the law may have changed since): a stale one is computed again.
    computed["youngs"] = 99.0;
    std::ofstream(run / "dem/elastic_test.json", std::ios::trunc) << computed.dump();
    ASSERT_NE(run_swellcheck({"compare", run.string()}).status, rundir::exit_status::bad_input);
    EXPECT_EQ(nlohmann::json::parse(read_file(run / "dem/elastic_test.json")).at("youngs"), written.at("youngs"));
    const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
    EXPECT_TRUE(summary.contains("fit")) << summary.dump();
  }
} // namespace swellcheck::pipeline
