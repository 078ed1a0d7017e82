// The verdict tells the truth: a gradient run that never breaks fails its
// crack checks as not reached (or lists them as not applicable when the
// scene is elastic by design), a run far too fast for the model gets failed
// checks, a summary and a report instead of an exception, and every check a
// run makes is the check table's, its pass flag recomputable from its
// numbers. Small-swelling variants, a few seconds each.
#include "tests/test_support.h"

#include "compare/check_table.h"
#include "rundir/check_json.h"
#include "rundir/errors.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace swellcheck::pipeline
{
  namespace
  {
    using testing::read_file;
    using testing::run_swellcheck;
    using testing::ScratchDirectory;

    // small-swelling with `extra` PRM lines in its subsections, verified.
    nlohmann::json verify_variant(const ScratchDirectory &dir, const std::string &extra, int &status,
                                  std::string *err = nullptr, const double continuum_end_time = 300.0)
    {
      const auto scene = dir.write("variant.prm", "subsection Sample\n  set particles = 300\nend\n"
                                                  "subsection Continuum\n  set R0 = 10.1\n  set end time = " +
                                                    std::to_string(continuum_end_time) + "\nend\n" + extra);
      const auto result = run_swellcheck({"verify", scene.string(), "--out", (dir / "runs").string()});
      status            = result.status;
      if (err)
        *err = result.err;
      return nlohmann::json::parse(read_file(dir / "runs/variant/summary.json"));
    }

    // The Loading, Integration and Output lines of a run at swelling rate
    // `rate` to `end_time`, a snapshot every `interval`.
    std::string swelling_run(const std::string &rate, const std::string &end_time, const std::string &interval)
    {
      return "subsection Loading\n  set swelling rate = " + rate + "\nend\n" +
             "subsection Integration\n  set end time = " + end_time + "\nend\n" +
             "subsection Output\n  set snapshot interval = " + interval + "\nend\n";
    }

    // E_t = 0.01, E_gamma = 0, to t = 200 (before the first break): the
    // elastic test gives nu = 0.72 on 300 disks.
    const std::string soft_tangential_network =
      "subsection Contact\n  set tangential stiffness = 0.01\n  set rotational stiffness = 0\nend\n" +
      swelling_run("1e-5", "200", "20");

    const nlohmann::json &check_named(const nlohmann::json &summary, const std::string &name)
    {
      for (const auto &c : summary.at("checks"))
        if (c.at("name") == name)
          return c;
      throw std::runtime_error("no check " + name + " in the summary");
    }
  } // namespace

  TEST(Verdict, AGradientRunThatNeverBreaksFailsItsCrackChecksAsNotReached)
  {
    // alpha = 1e-5 to t = 200: small-swelling breaks its first bond near
    // t = 340.
    // On main before this test the run passed (its crack and strength
    // checks were dropped without a word).
    const ScratchDirectory dir;
    int                    status = -1;
    const auto summary = verify_variant(dir,
                                        swelling_run("1e-5", "200", "20"),
                                        status);
    EXPECT_EQ(status, rundir::exit_status::failure);
    EXPECT_EQ(summary.at("verdict"), "fail");
    for (const auto *name : {"crack.initiation_r_over_R", "crack.propagation_r_over_R"})
      {
        const auto &c = check_named(summary, name);
        EXPECT_FALSE(c.at("pass").get<bool>()) << c.dump();
        EXPECT_TRUE(c.at("applicable").get<bool>());
        const std::string reason = c.at("reason");
        EXPECT_NE(reason.find("not reached: no bond broke by t = "), std::string::npos) << reason;
        EXPECT_NE(reason.find("expected near t = "), std::string::npos) << reason;
      }
    // The paper's strength numbers say so too, outside the verdict.
    for (const auto &claim : summary.at("reproduction"))
      if (claim.at("claim").get<std::string>().find("sigma_th") != std::string::npos)
        {
          EXPECT_EQ(claim.at("status"), "not reproduced");
        }
  }

  TEST(Verdict, ASceneAtSwellingRateZeroPassesWhatHoldsAndListsTheRestAsNotApplicable)
  {
    // alpha = 0 is a scene a user can write: nothing moves. On main before
    // this test compare stopped ("the swelling rate is zero: nothing to
    // compare"), which failed every check of the table through
    // compare.analysis.
    const ScratchDirectory dir;
    int                    status = -1;
    std::string            err;
    const auto summary = verify_variant(dir,
                                        swelling_run("0", "200", "20"),
                                        status, &err);
    EXPECT_EQ(status, rundir::exit_status::success) << err;
    EXPECT_EQ(summary.at("verdict"), "pass");
    for (const auto *name : {"unloaded.broken_bonds", "unloaded.max_radius_strain",
                             "unloaded.max_force_change_over_yield"})
      {
        const auto &c = check_named(summary, name);
        EXPECT_TRUE(c.at("applicable").get<bool>()) << c.dump();
        EXPECT_TRUE(c.at("pass").get<bool>()) << c.dump();
      }
    for (const auto *name : {"compare.analysis", "fit.E_rate_exact_vs_independent", "crack.initiation_r_over_R"})
      {
        const auto &c = check_named(summary, name);
        EXPECT_FALSE(c.at("applicable").get<bool>()) << c.dump();
        EXPECT_NE(c.at("reason").get<std::string>().find("swelling rate 0"), std::string::npos) << c.dump();
      }
  }

  TEST(Verdict, AnElasticOnlySceneListsItsCrackChecksAsNotApplicable)
  {
    const ScratchDirectory dir;
    int                    status = -1;
    const auto summary = verify_variant(dir,
                                        swelling_run("1e-5", "200", "20") +
                                          "subsection Compare\n  set elastic only = true\nend\n",
                                        status);
    EXPECT_EQ(status, rundir::exit_status::success);
    const auto &c = check_named(summary, "crack.initiation_r_over_R");
    EXPECT_FALSE(c.at("applicable").get<bool>());
    EXPECT_NE(c.at("reason").get<std::string>().find("elastic only"), std::string::npos);
  }

  TEST(Verdict, ARunFarTooFastForTheModelGetsFailedChecksASummaryAndAReport)
  {
    // alpha = 1e-2, a thousand times the quasi-static limit: the first bond
    // breaks before any snapshot after t = 0. On main before this test
    // compare stopped with an exception: no summary, no report.
    const ScratchDirectory dir;
    int                    status = -1;
    std::string            err;
    const auto summary = verify_variant(dir,
                                        swelling_run("1e-2", "60", "2"),
                                        status, &err, 60.0);
    EXPECT_EQ(status, rundir::exit_status::failure) << err;
    EXPECT_EQ(summary.at("verdict"), "fail");
    const auto &c = check_named(summary, "compare.analysis");
    EXPECT_FALSE(c.at("pass").get<bool>());
    EXPECT_FALSE(c.at("reason").get<std::string>().empty());
    // Every other gradient check is listed, failed for the same reason.
    EXPECT_FALSE(check_named(summary, "fit.E_rate_exact_vs_independent").at("pass").get<bool>());
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "runs/variant/report/index.html"));
    EXPECT_NE(read_file(dir / "runs/variant/report/index.html").find("could not be completed"),
              std::string::npos);
  }

  TEST(Verdict, EveryCheckIsTheTablesAndItsPassFlagFollowsFromItsNumbers)
  {
    const ScratchDirectory dir;
    int                    status = -1;
    const auto             summary = verify_variant(dir, "", status);
    ASSERT_EQ(status, rundir::exit_status::success);
    const auto checks = rundir::checks_from_json(summary.at("checks"), "summary.json");
    ASSERT_GE(checks.size(), compare::check_table().size() - 1); // one variant of crack.initiation
    for (const auto &c : checks)
      {
        SCOPED_TRACE(c.name);
        // The spec of this name (either variant of crack.initiation).
        bool found = false;
        for (const auto &spec : compare::check_table())
          if (spec.name == c.name && c.note == spec.note())
            {
              found = true;
              EXPECT_EQ(c.kind, spec.kind);
            }
        EXPECT_TRUE(found) << "the note in summary.json is not the table's";
        if (c.applicable)
          {
            EXPECT_EQ(c.pass, compare::passes(c.value, c.reference, c.tolerance, c.kind));
          }
      }
  }
  TEST(Verdict, ANetworkWithASoftTangentialSpringIsAMaterialNotBadInput)
  {
    // E_t = 0.01, E_gamma = 0: the elastic test gives nu = 0.72, admissible
    // for the 2D moduli in plane stress. On main before this test the run
    // exited 2, blaming the scene file for a Poisson ratio outside (-1, 0.5).
    const ScratchDirectory dir;
    int                    status = -1;
    std::string            err;
    const auto summary = verify_variant(dir,
                                        soft_tangential_network,
                                        status, &err);
    EXPECT_NE(status, rundir::exit_status::bad_input) << err;
    EXPECT_GT(summary.at("fit").at("nu_independent").get<double>(), 0.5);
    EXPECT_TRUE(check_named(summary, "sample.elastic_test_admissible").at("pass").get<bool>());
  }

  TEST(Verdict, TheSameNetworkInPlaneStrainIsAFailedCheckOfTheModel)
  {
    // nu = 0.72 is no material in plane strain: the sample's own moduli
    // fail sample.elastic_test_admissible (exit 1), the scene is not blamed.
    const ScratchDirectory dir;
    int                    status = -1;
    std::string            err;
    const auto summary = verify_variant(dir,
                                        soft_tangential_network +
                                          "subsection Continuum\n  set plane = plane strain\nend\n",
                                        status, &err);
    EXPECT_EQ(status, rundir::exit_status::failure) << err;
    const auto &c = check_named(summary, "sample.elastic_test_admissible");
    EXPECT_FALSE(c.at("pass").get<bool>());
    EXPECT_NE(c.at("reason").get<std::string>().find("plane strain"), std::string::npos);
  }
} // namespace swellcheck::pipeline

namespace swellcheck::pipeline
{
  TEST(Verdict, RequireReproductionCountsTheClaimsInTheExitStatus)
  {
    // small-swelling passes its verification checks; its sample's solid
    // fraction (about 0.84) does not reproduce the paper's 0.89. By default
    // that leaves the exit status alone; with the flag it fails it, and
    // says which claim.
    const testing::ScratchDirectory dir;
    const auto result = testing::run_swellcheck(
      {"verify", "small-swelling", "--out", (dir / "runs").string(), "--require-reproduction"});
    const auto summary = nlohmann::json::parse(testing::read_file(dir / "runs/small-swelling/summary.json"));
    EXPECT_EQ(summary.at("verdict"), "pass");
    EXPECT_EQ(result.status, rundir::exit_status::failure) << result.err;
    EXPECT_NE(result.err.find("--require-reproduction"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("small-swelling: solid fraction of the sample"), std::string::npos) << result.err;
  }
} // namespace swellcheck::pipeline
