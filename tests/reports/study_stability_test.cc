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
