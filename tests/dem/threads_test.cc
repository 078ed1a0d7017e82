// The DEM's results do not depend on its thread count (dem/threads.h): a
// run on one thread and the same run on two agree in every bit, through
// ruptures and the frictional contacts they leave.
#include "dem/sample_preparation.h"
#include "dem/simulation.h"
#include "dem/threads.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    std::uint64_t bits(const double value)
    {
      std::uint64_t b;
      std::memcpy(&b, &value, sizeof b);
      return b;
    }

    RunResult run_on(const unsigned threads, const Sample &sample, const Parameters &parameters)
    {
      set_thread_count(threads);
      EXPECT_EQ(thread_count(), threads);
      Simulation simulation(sample, parameters);
      RunResult result = simulation.run();
      set_thread_count(0);
      return result;
    }

    void expect_same_bits(const std::vector<double> &a, const std::vector<double> &b, const std::string &what)
    {
      ASSERT_EQ(a.size(), b.size()) << what;
      std::size_t differing = 0;
      for (std::size_t k = 0; k < a.size(); ++k)
        differing += bits(a[k]) != bits(b[k]);
      EXPECT_EQ(differing, 0u) << what << ": " << differing << " of " << a.size() << " values differ";
    }
  } // namespace

  TEST(Threads, OneAndTwoThreadsGiveTheSameBits)
  {
    // Above parallel_threshold particles and over several reduction blocks
    // of bonds, so that two threads do split every loop; swelling fast
    // enough that bonds break within the run.
    const Sample sample = testing::lattice(3200, 1.2, 3);
    ASSERT_GE(sample.particles.size(), parallel_threshold);
    ASSERT_GE(sample.bonds.size(), 4 * reduction_block);
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 2e-3;
    p.integration.end_time = 40.0;
    p.integration.snapshot_times = {20.0};
    const RunResult one = run_on(1, sample, p);
    const RunResult two = run_on(2, sample, p);

    ASSERT_GT(one.breaks.size(), 10u) << "the run is meant to go through ruptures";
    ASSERT_EQ(one.steps, two.steps);
    ASSERT_EQ(one.series.size(), two.series.size());
    for (std::size_t r = 0; r < one.series.size(); ++r)
      ASSERT_EQ(std::memcmp(&one.series[r], &two.series[r], sizeof(SeriesRow)), 0) << "series row " << r;
    ASSERT_EQ(one.breaks.size(), two.breaks.size());
    for (std::size_t b = 0; b < one.breaks.size(); ++b)
      {
        const BreakRecord &x = one.breaks[b], &y = two.breaks[b];
        EXPECT_EQ(x.step, y.step);
        EXPECT_EQ(x.particle_i, y.particle_i);
        EXPECT_EQ(x.particle_j, y.particle_j);
        EXPECT_EQ(bits(x.x), bits(y.x));
        EXPECT_EQ(bits(x.normal_force), bits(y.normal_force));
        EXPECT_EQ(bits(x.zeta), bits(y.zeta));
      }
    ASSERT_EQ(one.snapshots.size(), 1u);
    ASSERT_EQ(two.snapshots.size(), 1u);
    for (const auto &[a, b] : {std::pair{&one.snapshots[0], &two.snapshots[0]},
                               std::pair{&one.final_state, &two.final_state}})
      {
        expect_same_bits(a->particles.x, b->particles.x, "x");
        expect_same_bits(a->particles.y, b->particles.y, "y");
        expect_same_bits(a->particles.diameter, b->particles.diameter, "D");
        expect_same_bits(a->particles.vx, b->particles.vx, "vx");
        expect_same_bits(a->particles.omega, b->particles.omega, "omega");
        expect_same_bits(a->particles.rotation, b->particles.rotation, "rotation");
        ASSERT_EQ(a->contacts.size(), b->contacts.size());
        std::vector<double> fa, fb;
        for (std::size_t c = 0; c < a->contacts.size(); ++c)
          {
            fa.insert(fa.end(), {a->contacts[c].normal_force, a->contacts[c].tangential_force, a->contacts[c].force_x});
            fb.insert(fb.end(), {b->contacts[c].normal_force, b->contacts[c].tangential_force, b->contacts[c].force_x});
          }
        expect_same_bits(fa, fb, "contact forces");
      }
  }

  TEST(Threads, ASamplePreparedOnOneAndTwoThreadsHasTheSameBits)
  {
    // The compaction's frictional contacts by blocks on the threads, their
    // loads gathered particle by particle: the same sample in every bit.
    SampleParameters sample;
    sample.particles = 3200;
    sample.placement = Placement::front;
    const auto prepare = [&](const unsigned threads) {
      set_thread_count(threads);
      PreparedSample prepared = SamplePreparation(sample, ContactParameters{}).run();
      set_thread_count(0);
      return prepared;
    };
    const PreparedSample one = prepare(1), two = prepare(2);
    ASSERT_GE(one.sample.particles.size(), parallel_threshold);
    expect_same_bits(one.sample.particles.x, two.sample.particles.x, "x");
    expect_same_bits(one.sample.particles.y, two.sample.particles.y, "y");
    ASSERT_EQ(one.sample.bonds.size(), two.sample.bonds.size());
    EXPECT_EQ(one.sample.bonds.i, two.sample.bonds.i);
    EXPECT_EQ(one.sample.bonds.j, two.sample.bonds.j);
    for (std::size_t k = 0; k < one.stages.size(); ++k)
      EXPECT_EQ(one.stages[k].steps, two.stages[k].steps) << one.stages[k].name;
  }
} // namespace swellcheck::dem
