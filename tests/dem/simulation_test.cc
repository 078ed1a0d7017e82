// Unit tests of the runner: end conditions, records, snapshots, streaming,
// and of the small-argument series used in the per-particle loops.
#include "dem/series_expansions.h"
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swellcheck::dem
{
  TEST(SeriesExpansions, AgreeWithTheLibraryToRoundOff)
  {
    for (double x = -2e-2; x <= 2e-2; x += 1.37e-5)
      {
        double s, c;
        sincos_of_small(x, s, c);
        // 2 ulp: the truncation is below 1e-25 relative; the Horner
        // evaluation rounds a few times at the level of one ulp.
        EXPECT_NEAR(s, std::sin(x), 2 * std::numeric_limits<double>::epsilon() * std::fabs(std::sin(x))) << x;
        EXPECT_NEAR(c, std::cos(x), 2 * std::numeric_limits<double>::epsilon()) << x;
        EXPECT_NEAR(exp_of_small(x * 0.1), std::exp(x * 0.1), 2 * std::numeric_limits<double>::epsilon()) << x;
      }
  }

  TEST(Simulation, FirstBreakStopsTheRunAndIsRecorded)
  {
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 1e-4;
    p.integration.end_time = 1e4;
    p.integration.end_condition = EndCondition::first_break;
    Simulation simulation(testing::lattice(61, 1.2, 2), p);
    std::size_t streamed_breaks = 0, streamed_rows = 0;
    simulation.set_observer({[&](const SeriesRow &) { ++streamed_rows; },
                             [&](const BreakRecord &) { ++streamed_breaks; }, {}});
    const RunResult result = simulation.run();
    EXPECT_EQ(result.stop_reason, StopReason::first_break);
    ASSERT_GE(result.breaks.size(), 1u);
    EXPECT_EQ(streamed_breaks, result.breaks.size());
    EXPECT_EQ(streamed_rows, result.series.size());
    const BreakRecord &b = result.breaks.front();
    // The run stops at the end of the step in which the bond broke.
    EXPECT_EQ(b.step, result.steps);
    EXPECT_NEAR(b.time, result.final_state.time, 1e-9);
    EXPECT_GE(b.zeta, 0.0);
    EXPECT_NEAR(b.zeta, yield_function(b.normal_force, b.tangential_force, b.moment,
                                       {p.contact.normal_yield_force, p.contact.tangential_yield_force,
                                        p.contact.yield_moment}),
                1e-12);
    const double r = std::hypot(b.x - simulation.frame().centre_x, b.y - simulation.frame().centre_y);
    EXPECT_NEAR(b.r_over_R, r / result.final_state.radius, 1e-12);
    // The last series row is the stop and counts the break.
    EXPECT_EQ(result.series.back().step, result.steps);
    EXPECT_EQ(result.series.back().broken_bonds, result.breaks.size());
    EXPECT_EQ(result.series.back().intact_bonds + result.breaks.size(), testing::lattice(61, 1.2, 2).bonds.size());
    // The broken pair is no longer a bond in the final snapshot.
    for (const ContactRecord &c : result.final_state.contacts)
      if (c.bonded)
        {
          EXPECT_FALSE(std::min(c.particle_i, c.particle_j) == std::min(b.particle_i, b.particle_j) &&
                       std::max(c.particle_i, c.particle_j) == std::max(b.particle_i, b.particle_j));
        }
  }

  TEST(Simulation, SeriesAndSnapshotsAtTheRequestedTimes)
  {
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 1e-5;
    p.integration.end_time = 20.0;
    p.integration.series_interval = 7;
    p.integration.snapshot_times = {15.0, 0.0, 5.5};
    Simulation simulation(testing::lattice(19), p);
    const RunResult result = simulation.run();
    EXPECT_EQ(result.stop_reason, StopReason::end_time);
    ASSERT_EQ(result.snapshots.size(), 3u);
    const double dt = result.time_step;
    const double requested[] = {0.0, 5.5, 15.0};
    for (int k = 0; k < 3; ++k)
      {
        // Taken at the end of the first step reaching the requested time.
        EXPECT_GE(result.snapshots[k].time, requested[k] - 1e-12);
        EXPECT_LT(result.snapshots[k].time, requested[k] + dt);
        EXPECT_EQ(result.snapshots[k].particles.x.size(), 19u);
        EXPECT_EQ(result.snapshots[k].contacts.size(), testing::lattice(19).bonds.size());
      }
    for (std::size_t k = 0; k + 1 < result.series.size(); ++k)
      EXPECT_EQ(result.series[k].step, 7 * k);
    EXPECT_GE(result.final_state.time, 20.0 - 1e-9);
    EXPECT_LT(result.final_state.time, 20.0 + dt);
    // Contact records carry what the stress needs: l = x_j - x_i, force on j.
    for (const ContactRecord &c : result.final_state.contacts)
      {
        const auto &q = result.final_state.particles;
        EXPECT_DOUBLE_EQ(c.branch_x, q.x[c.particle_j] - q.x[c.particle_i]);
        EXPECT_DOUBLE_EQ(c.branch_y, q.y[c.particle_j] - q.y[c.particle_i]);
      }
  }

  TEST(Simulation, RejectsBadSamples)
  {
    Parameters p = testing::quiet_parameters();
    EXPECT_THROW(Simulation(Sample{}, p), std::invalid_argument);
    p.loading.field = SwellingField::single_particle;
    p.loading.particle = 12345;
    EXPECT_THROW(Simulation(testing::lattice(19), p), std::invalid_argument);
  }
} // namespace swellcheck::dem
