// The studies: work-precision (its continuum part), stability, ensemble.
// `swellcheck study work-precision` (its continuum part): every setting
// runs, the adaptive ones keep their error within their tolerance, and the
// page holds its two charts.
#include "reports/csv_reader.h"
#include "reports/errors.h"

#include "test_support.h"

#include <gtest/gtest.h>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Study, WorkPrecisionContinuumPart)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"study", "work-precision", "--out", dir.path().string()});
    // The DEM part is not built yet: the study says so with status 3.
    EXPECT_EQ(result.status, exit_status::not_built_yet) << result.err;
    EXPECT_NE(result.err.find("DEM part is not built yet"), std::string::npos) << result.err;
    const auto table = CsvTable::read(dir / "study/work-precision/continuum.csv");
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
    const std::string html = read_file(dir / "study/work-precision/index.html");
    std::size_t       svgs = 0;
    for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
      ++svgs;
    EXPECT_EQ(svgs, 2u);
    EXPECT_NE(html.find("The cheapest setting reaching"), std::string::npos);
  }
} // namespace swellcheck::reports
// `swellcheck study stability`: every DEM run either completes or is
// stopped by the instability detection; small steps are stable, twice the
// critical step with damping is not; the continuum integrators stop at the
// blow-up of R(t).
#include "reports/csv_reader.h"
#include "reports/errors.h"

#include "test_support.h"

#include <gtest/gtest.h>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Study, StabilityMaps)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"study", "stability", "--out", dir.path().string()});
    EXPECT_EQ(result.status, exit_status::not_built_yet) << result.err;
    const auto dem = CsvTable::read(dir / "study/stability/dem_time_step.csv");
    ASSERT_EQ(dem.rows(), 45u);
    for (std::size_t r = 0; r < dem.rows(); ++r)
      {
        const double fraction = dem.number(r, "time_step_fraction");
        const bool   stable   = dem.number(r, "stable") != 0.0;
        // Half the critical step is stable at every damping; twice it is
        // unstable once damping acts (the bound is exact for the undamped
        // normal mode only, and loose by up to 2x in dt elsewhere).
        if (fraction <= 0.5)
          EXPECT_TRUE(stable) << "fraction " << fraction << ", damping " << dem.number(r, "damping_ratio");
        if (fraction >= 2.0 && dem.number(r, "damping_ratio") >= 0.1)
          EXPECT_FALSE(stable) << "fraction " << fraction;
        if (!stable)
          EXPECT_NE(dem.text(r, "detected"), "completed");
      }
    const auto continuum = CsvTable::read(dir / "study/stability/continuum_blowup.csv");
    ASSERT_EQ(continuum.rows(), 18u);
    for (std::size_t r = 0; r < continuum.rows(); ++r)
      {
        const double alpha_t   = continuum.number(r, "alpha_t");
        const bool   completed = continuum.number(r, "completed") != 0.0;
        // R(t) of the rate equations blows up near alpha t = 1.43
        // (continuum/rate_exact.md): below 1.4 every integrator completes,
        // at the paper's 1.5 every one stops.
        if (alpha_t <= 1.4)
          EXPECT_TRUE(completed) << continuum.text(r, "integrator") << " " << alpha_t;
        if (alpha_t >= 1.5)
          EXPECT_FALSE(completed) << continuum.text(r, "integrator") << " " << alpha_t;
      }
    EXPECT_NE(read_file(dir / "study/stability/index.html").find("<svg"), std::string::npos);
  }
} // namespace swellcheck::reports

#include "reports/studies.h"

#include <sstream>

namespace swellcheck::reports
{
  TEST(Study, EnsembleOfTwoSmallSamples)
  {
    const ScratchDirectory dir;
    std::ostringstream     log;
    EXPECT_EQ(run_ensemble_study(dir.path(), log, {300}, {1, 2}), exit_status::success) << log.str();
    const auto table = CsvTable::read(dir / "study/ensemble/ensemble.csv");
    ASSERT_EQ(table.rows(), 2u);
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        // The paper's point: the measured tensile strength lies well below
        // the theoretical n_c <l> f_n^y, and the strongest tensile force
        // well above the mean.
        EXPECT_GT(table.number(r, "strength_ratio"), 1.5);
        EXPECT_GT(table.number(r, "force_ratio"), 1.5);
        EXPECT_GT(table.number(r, "E"), 0.0);
      }
    // Two seeds give two samples.
    EXPECT_NE(table.number(0, "E_independent"), table.number(1, "E_independent"));
    EXPECT_NE(read_file(dir / "study/ensemble/index.html").find("<svg"), std::string::npos);
  }
} // namespace swellcheck::reports

namespace swellcheck::reports
{
  TEST(Study, AdequacyOnTheSmallScene)
  {
    const ScratchDirectory dir;
    std::ostringstream     log;
    EXPECT_EQ(run_adequacy_study(dir.path(), log, "small-swelling"), exit_status::success) << log.str();
    const auto table = CsvTable::read(dir / "study/adequacy/adequacy.csv");
    ASSERT_GT(table.rows(), 5u * 8u); // five variants, every check and fit.E
    std::size_t fixed_mass = 0;
    for (std::size_t r = 0; r < table.rows(); ++r)
      if (table.text(r, "variant") == "fixed-mass" && table.number(r, "tolerance") > 0.0)
        {
          ++fixed_mass;
          // Whether mass follows the diameter is invisible quasi-statically
          // (the DEM's own test: 3e-7 of the largest force): no check moves
          // by half its tolerance.
          EXPECT_LT(table.number(r, "change_over_tolerance"), 0.5) << table.text(r, "check");
        }
    EXPECT_GE(fixed_mass, 8u);
    EXPECT_NE(read_file(dir / "study/adequacy/index.html").find("does not matter"), std::string::npos);
  }
} // namespace swellcheck::reports
