// The studies: work-precision, stability, ensemble, adequacy.
//   work-precision: every continuum setting runs, the adaptive ones keep
//     their error within their tolerance; the DEM time step converges and its
//     error is far below the model's, the fastest swelling rate loses the
//     agreement; every chart has a caption.
//   stability: every DEM run either completes or is stopped by the
//     instability detection; up to the critical step every run is stable,
//     and each damping finds its limit above it; the swelling rate map loses
//     the quasi-static agreement at the fast end; the continuum integrators
//     stop at the blow-up of R(t).
//   ensemble, adequacy: small runs of each; a sample that cannot be prepared
//     is a stopped point of the size sweep.
#include "pipeline/pipeline.h"
#include "rundir/csv_reader.h"

#include "rundir/errors.h"
#include "studies/studies.h"
#include "studies/study_dem_sweeps.h"
#include "studies/study_runs.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace swellcheck::studies
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Study, WorkPrecision)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck(
      {"study", "work-precision", "--sizes", "300", "--out", dir.path().string()});
    EXPECT_EQ(result.status, rundir::exit_status::success) << result.err;
    const auto table = rundir::CsvTable::read(dir / "study/work-precision/continuum.csv");
    ASSERT_EQ(table.rows(), 20u);
    std::size_t adaptive = 0;
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        EXPECT_EQ(table.number(r, "failed"), 0.0) << table.text(r, "method");
        if (table.text(r, "method").rfind("mesh sweep", 0) == 0)
          continue;
        ++adaptive;
        // Adaptive error control at rtol keeps the global error of this
        // smooth problem within ten times rtol (SUNDIALS controls the local
        // error; the helper's convergence tests measured below rtol).
        EXPECT_LE(table.number(r, "R_error"), 10.0 * table.number(r, "rtol"))
          << table.text(r, "method") << " rtol " << table.number(r, "rtol");
      }
    EXPECT_EQ(adaptive, 12u);

    // The DEM part: 5 time steps, 5 swelling rates, 1 size.
    const auto dem = rundir::CsvTable::read(dir / "study/work-precision/dem.csv");
    ASSERT_EQ(dem.rows(), 11u);
    for (std::size_t r = 0; r < 5; ++r)
      {
        ASSERT_EQ(dem.text(r, "sweep"), "time step");
        // The time step's own error stays far below the tolerances (0.1 of
        // the strain for R): the scenes' default fraction is not what limits
        // the agreement.
        EXPECT_LT(dem.number(r, "E_error_vs_reference"), 1e-3) << dem.number(r, "value");
        EXPECT_LT(dem.number(r, "R_error_vs_reference"), 1e-3) << dem.number(r, "value");
        EXPECT_EQ(dem.number(r, "checks_pass"), 1.0) << dem.number(r, "value");
      }
    // Convergence: the smallest step (row 4, 0.0625) is closer to the
    // reference than the largest (row 0, 1).
    EXPECT_LT(dem.number(4, "R_error_vs_reference"), dem.number(0, "R_error_vs_reference"));
    EXPECT_LT(dem.number(4, "E_error_vs_reference"), dem.number(0, "E_error_vs_reference"));
    // The swelling rate (rows 5..9, 1e-4 down to 1e-6): the fastest loses
    // the quasi-static agreement (a check fails, R drifts), the slowest
    // keeps it.
    ASSERT_EQ(dem.text(5, "sweep"), "swelling rate");
    EXPECT_EQ(dem.number(5, "checks_pass"), 0.0);
    EXPECT_EQ(dem.number(9, "checks_pass"), 1.0);
    EXPECT_GT(dem.number(5, "R_error_over_strain"), 2.0 * dem.number(9, "R_error_over_strain"));
    EXPECT_EQ(dem.text(10, "sweep"), "sample size");

    const std::string html = read_file(dir / "study/work-precision/index.html");
    std::size_t       svgs = 0, captions = 0;
    for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
      ++svgs;
    for (auto at = html.find("<figcaption>"); at != std::string::npos; at = html.find("<figcaption>", at + 1))
      ++captions;
    EXPECT_EQ(svgs, 7u);
    EXPECT_EQ(captions, 7u) << "every chart has its caption";
    // The rate sweep's dynamic runs against the quasi-static run: from the
    // fastest rate (1e-4) to the slowest (1e-6) they close in on it. E's
    // difference falls to the fit's own scatter (1e-5 to 2e-4 on three
    // samples) at the two slowest rates, and is small or large by chance
    // at the fast ones (a fit to a run far from equilibrium: 6e-4 at 1e-4
    // and 3e-2 at 3e-5 on one sample): against the fast rates' largest,
    // both slow ones below a tenth and the smaller of them below 1%.
    const auto methods = rundir::CsvTable::read(dir / "study/work-precision/dem_vs_quasi_static.csv");
    ASSERT_EQ(methods.rows(), 5u);
    double largest_fast_E = 0.0;
    for (std::size_t r = 0; r < 3; ++r)
      largest_fast_E = std::max(largest_fast_E, methods.number(r, "E_difference"));
    EXPECT_LT(methods.number(3, "E_difference"), 0.1 * largest_fast_E);
    EXPECT_LT(methods.number(4, "E_difference"), 0.1 * largest_fast_E);
    EXPECT_LT(std::min(methods.number(3, "E_difference"), methods.number(4, "E_difference")),
              0.01 * largest_fast_E);
    EXPECT_LT(methods.number(4, "R_difference"), 0.01 * methods.number(0, "R_difference"));
    EXPECT_LT(methods.number(4, "first_break_load_difference"), 1e-3 * methods.number(0, "first_break_load_difference"));
    EXPECT_LT(methods.number(4, "first_break_load_difference"), 1e-4);
    EXPECT_NE(html.find("Quasi-static limit"), std::string::npos);
    EXPECT_NE(html.find("The cheapest setting reaching"), std::string::npos);
    EXPECT_NE(html.find("observed order"), std::string::npos);
  }

  TEST(Study, StabilityMaps)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"study", "stability", "--out", dir.path().string()});
    EXPECT_EQ(result.status, rundir::exit_status::success) << result.err;
    const auto dem = rundir::CsvTable::read(dir / "study/stability/dem_time_step.csv");
    ASSERT_EQ(dem.rows(), 55u);
    std::map<double, bool> diverged; // damping ratio -> some fraction was unstable
    for (std::size_t r = 0; r < dem.rows(); ++r)
      {
        const double fraction = dem.number(r, "time_step_fraction");
        const double damping  = dem.number(r, "damping_ratio");
        const bool   stable   = dem.number(r, "stable") != 0.0;
        // The critical step is a bound (dem/time_step.h): every fraction up
        // to 1 is stable at every damping; above it, every damping finds its
        // limit within the map, and the instability is detected.
        if (fraction <= 1.0)
          {
            EXPECT_TRUE(stable) << "fraction " << fraction << ", damping " << damping;
          }
        if (!stable)
          {
            diverged[damping] = true;
            EXPECT_NE(dem.text(r, "detected"), "completed");
          }
      }
    EXPECT_EQ(diverged.size(), 5u) << "every damping ratio has an unstable fraction in the map";
    // The swelling rate map: 5 rates on 300 disks, 4 on 1133; for each size
    // the slowest rate keeps the quasi-static agreement and the fastest
    // loses it.
    const auto rates = rundir::CsvTable::read(dir / "study/stability/swelling_rate.csv");
    ASSERT_EQ(rates.rows(), 9u);
    EXPECT_EQ(rates.number(0, "checks_pass"), 0.0);
    EXPECT_EQ(rates.number(4, "checks_pass"), 1.0);
    EXPECT_EQ(rates.number(5, "checks_pass"), 0.0);
    EXPECT_EQ(rates.number(8, "checks_pass"), 1.0);
    // The larger sample has the longer wave transit time.
    EXPECT_GT(rates.number(5, "transit_time"), 1.5 * rates.number(0, "transit_time"));
    for (std::size_t r = 0; r < rates.rows(); ++r)
      {
        EXPECT_NEAR(rates.number(r, "alpha_R0_over_c"),
                    std::abs(rates.number(r, "value")) * rates.number(r, "transit_time"),
                    1e-12 * rates.number(r, "alpha_R0_over_c"));
        // A point that fails names the checks it failed (a stopped one has
        // its reason under "stopped" instead).
        if (!rates.text(r, "stopped").empty())
          continue;
        EXPECT_EQ(rates.text(r, "failed_checks").empty(), rates.number(r, "checks_pass") == 1.0)
          << rates.text(r, "failed_checks");
      }
    EXPECT_NE(rates.text(0, "failed_checks").find("sigma_max.linearity_r_squared"), std::string::npos)
      << rates.text(0, "failed_checks");
    const auto continuum = rundir::CsvTable::read(dir / "study/stability/continuum_blowup.csv");
    ASSERT_EQ(continuum.rows(), 18u);
    for (std::size_t r = 0; r < continuum.rows(); ++r)
      {
        const double alpha_t   = continuum.number(r, "alpha_t");
        const bool   completed = continuum.number(r, "completed") != 0.0;
        // R(t) of the rate equations blows up near alpha t = 1.43
        // (continuum/rate_exact.md): below 1.4 every integrator completes,
        // at the paper's 1.5 every one stops.
        if (alpha_t <= 1.4)
          {
            EXPECT_TRUE(completed) << continuum.text(r, "integrator") << " " << alpha_t;
          }
        if (alpha_t >= 1.5)
          {
            EXPECT_FALSE(completed) << continuum.text(r, "integrator") << " " << alpha_t;
          }
      }
    EXPECT_NE(read_file(dir / "study/stability/index.html").find("<svg"), std::string::npos);
  }

  TEST(Study, EnsembleOfTwoSmallSamples)
  {
    const ScratchDirectory dir;
    std::ostringstream     log;
    EXPECT_EQ(run_ensemble_study(dir.path(), log, {300}, {1, 2}), rundir::exit_status::success) << log.str();
    const auto table = rundir::CsvTable::read(dir / "study/ensemble/ensemble.csv");
    ASSERT_EQ(table.rows(), 2u);
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        // The paper's point: the measured tensile strength lies well below
        // the theoretical n_c <l> f_n^y, and the strongest tensile force
        // well above the sample's mean; the failure zone's mean is nearer.
        EXPECT_GT(table.number(r, "strength_ratio"), 1.5);
        EXPECT_GT(table.number(r, "force_ratio_sample"), 1.5);
        EXPECT_LT(table.number(r, "force_ratio"), table.number(r, "force_ratio_sample"));
        EXPECT_GT(table.number(r, "E"), 0.0);
      }
    // The reproduction table with the ensemble's intervals: each claim's
    // value is the mean over the seeds, inside its interval.
    const auto reproduction = nlohmann::json::parse(read_file(dir / "study/ensemble/reproduction.json"));
    ASSERT_TRUE(reproduction.contains("300"));
    bool strength_seen = false;
    for (const auto &claim : reproduction["300"])
      if (claim["claim"] == "sigma_th / sigma_y at crack initiation")
        {
          strength_seen = true;
          EXPECT_NEAR(claim["value"].get<double>(),
                      0.5 * (table.number(0, "strength_ratio") + table.number(1, "strength_ratio")), 1e-9);
          EXPECT_LT(claim["interval"][0].get<double>(), claim["value"].get<double>());
          EXPECT_GT(claim["interval"][1].get<double>(), claim["value"].get<double>());
          const bool inside = claim["interval"][0].get<double>() <= 4.3 && 4.3 <= claim["interval"][1].get<double>();
          EXPECT_EQ(claim["status"] == "reproduced", inside);
        }
    EXPECT_TRUE(strength_seen);
    // Two seeds give two samples.
    EXPECT_NE(table.number(0, "E_independent"), table.number(1, "E_independent"));
    EXPECT_NE(read_file(dir / "study/ensemble/index.html").find("<svg"), std::string::npos);
    // One size: the size trend is not fitted, and the page says why.
    const auto trend = nlohmann::json::parse(read_file(dir / "study/ensemble/trend.json"));
    EXPECT_TRUE(trend["strength_ratio"]["per_decade"].is_null());
    EXPECT_NE(read_file(dir / "study/ensemble/index.html").find("needs three values over two sizes"),
              std::string::npos);
  }

  TEST(Study, AResumedEnsembleReadsBackTheMembersThatFinishedForTheSameParametersAndRunsTheOthers)
  {
    const ScratchDirectory dir;
    std::ostringstream     log;
    const auto table_value = [&] {
      return rundir::CsvTable::read(dir / "study/ensemble/ensemble.csv").number(0, "strength_ratio");
    };
    ASSERT_EQ(run_ensemble_study(dir.path(), log, {300}, {1}), rundir::exit_status::success) << log.str();
    const double measured = table_value();
    // A mark in the finished member's summary: read back, it shows.
    const auto summary_file = dir / "study/ensemble/runs/swelling-300-seed-1/summary.json";
    auto       summary      = nlohmann::json::parse(read_file(summary_file));
    summary["strength"]["ratio"] = 123.0;
    std::ofstream(summary_file) << summary.dump();
    ASSERT_EQ(run_ensemble_study(dir.path(), log, {300}, {1}, true), rundir::exit_status::success) << log.str();
    EXPECT_EQ(table_value(), 123.0) << "read back, not run again";
    EXPECT_NE(log.str().find("swelling-300-seed-1: finished earlier for the same parameters"), std::string::npos);
    // Gathered into another study's directory, it is read back there too.
    const std::filesystem::path other = dir / "gathered";
    std::filesystem::create_directories(other / "study/ensemble/runs");
    std::filesystem::copy(dir / "study/ensemble/runs/swelling-300-seed-1",
                          other / "study/ensemble/runs/swelling-300-seed-1", std::filesystem::copy_options::recursive);
    ASSERT_EQ(run_ensemble_study(other, log, {300}, {1}, true), rundir::exit_status::success) << log.str();
    EXPECT_EQ(rundir::CsvTable::read(other / "study/ensemble/ensemble.csv").number(0, "strength_ratio"), 123.0);
    // Without --resume it runs again.
    ASSERT_EQ(run_ensemble_study(dir.path(), log, {300}, {1}), rundir::exit_status::success) << log.str();
    EXPECT_EQ(table_value(), measured);
    // Other parameters (a --set): run again, whatever is on disk.
    summary = nlohmann::json::parse(read_file(summary_file));
    summary["strength"]["ratio"] = 123.0;
    std::ofstream(summary_file) << summary.dump();
    pipeline::use_scene_overrides({"Contact/tangential stiffness=0.25"});
    const int status = run_ensemble_study(dir.path(), log, {300}, {1}, true);
    pipeline::use_scene_overrides({});
    ASSERT_EQ(status, rundir::exit_status::success) << log.str();
    EXPECT_NE(table_value(), 123.0);
    EXPECT_NE(table_value(), measured) << "another E_t, another strength";
    // A member stopped before its end leaves no record, and one that
    // stopped with a failure says so: both run again.
    const auto record_file = dir / "study/ensemble/runs/swelling-300-seed-1/study_member.json";
    const auto base        = dir / "study/ensemble/base.prm";
    const std::string overrides = "subsection Sample\n  set particles = 300\n  set seed = 1\nend\n";
    pipeline::use_scene_overrides({"Contact/tangential stiffness=0.25"});
    EXPECT_TRUE(finished_study_member(base, overrides, dir / "study/ensemble/runs", "swelling-300-seed-1"));
    auto record = nlohmann::json::parse(read_file(record_file));
    record["failure"] = "a stop";
    std::ofstream(record_file) << record.dump();
    EXPECT_FALSE(finished_study_member(base, overrides, dir / "study/ensemble/runs", "swelling-300-seed-1"));
    std::filesystem::remove(record_file);
    EXPECT_FALSE(finished_study_member(base, overrides, dir / "study/ensemble/runs", "swelling-300-seed-1"));
    pipeline::use_scene_overrides({});
  }

  TEST(Study, AdequacyOnTheSmallScene)
  {
    const ScratchDirectory dir;
    std::ostringstream     log;
    EXPECT_EQ(run_adequacy_study(dir.path(), log, {"small-swelling"}), rundir::exit_status::success) << log.str();
    const auto table = rundir::CsvTable::read(dir / "study/adequacy/adequacy.csv");
    ASSERT_GT(table.rows(), 5u * 8u); // five variants, every check and fit.E
    std::size_t mass_following = 0;
    for (std::size_t r = 0; r < table.rows(); ++r)
      if (table.text(r, "variant") == "mass-follows-diameter" && table.number(r, "tolerance") > 0.0)
        {
          ++mass_following;
          // Whether mass follows the diameter is invisible quasi-statically
          // (the DEM's own test: 3e-7 of the largest force): no check moves
          // by half its tolerance.
          EXPECT_LT(table.number(r, "change_over_tolerance"), 0.5) << table.text(r, "check");
        }
    // The six checks with a tolerance above 0 (radius, sigma_rt, fit of E,
    // zero crossing, linearity and slope of sigma_max; the paper's strength
    // numbers are the reproduction table's, not checks).
    EXPECT_GE(mass_following, 6u);
    EXPECT_NE(read_file(dir / "study/adequacy/index.html").find("it does not need "), std::string::npos);
  }

  TEST(Study, ASampleSizeTheScenesRefuseEndsTheSweepWithTheKeyNamed)
  {
    // Two disks: below Sample/particles' 200, whose preparation did not
    // settle (it was a stopped point of the sweep before the scenes refused
    // it). A size the scenes refuse is the study's bad input, not data.
    const ScratchDirectory dir;
    std::ostringstream     log;
    try
      {
        sample_size_sweep(dir.path(), {2}, log);
        ADD_FAILURE() << "a sweep over 2 disks ran";
      }
    catch (const rundir::InputError &error)
      {
        EXPECT_NE(std::string(error.what()).find("particles"), std::string::npos) << error.what();
      }
  }
} // namespace swellcheck::studies
