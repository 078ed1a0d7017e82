// Unit tests of the neighbour search (neighbour_grid.h).
#include "dem/neighbour_grid.h"
#include "dem/simulation.h"
#include "test_samples.h"

#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace swellcheck::dem
{
  TEST(NeighbourGrid, FindsExactlyThePairsWithinReachOfTheSkin)
  {
    // Random polydisperse disks in a box (seed 5), against all pairs.
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), 5);
    Particles p;
    for (int k = 0; k < 400; ++k)
      p.add(k, 20.0 * gsl_rng_uniform(rng.get()), 12.0 * gsl_rng_uniform(rng.get()),
            0.5 + gsl_rng_uniform(rng.get()), 1.0);
    const double skin = 0.1;
    NeighbourGrid grid(skin);
    const std::vector<std::uint64_t> found = grid.build(p);
    std::vector<std::uint64_t> expected;
    for (std::uint32_t a = 0; a < p.size(); ++a)
      for (std::uint32_t b = a + 1; b < p.size(); ++b)
        if (std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]) < 0.5 * (p.diameter[a] + p.diameter[b]) + skin)
          expected.push_back(pair_key(a, b));
    ASSERT_GT(expected.size(), 100u);
    EXPECT_EQ(found, expected);
  }

  TEST(NeighbourGrid, RebuildsOnlyWhenMotionOrGrowthCouldCloseTheSkin)
  {
    Particles p;
    p.add(0, 0.0, 0.0, 1.0, 1.0);
    p.add(1, 3.0, 0.0, 1.0, 1.0);
    NeighbourGrid grid(0.2);
    grid.build(p);
    EXPECT_FALSE(grid.needs_rebuild(p));
    p.x[0] += 0.099; // below skin / 2
    EXPECT_FALSE(grid.needs_rebuild(p));
    p.x[0] += 0.002; // beyond
    EXPECT_TRUE(grid.needs_rebuild(p));
    grid.build(p);
    p.diameter[1] += 2 * 0.101; // radius grows by more than skin / 2
    EXPECT_TRUE(grid.needs_rebuild(p));
  }

  TEST(NeighbourGrid, DisksThatStartFarApartMeetAndBounce)
  {
    // Two unbonded disks 3 diameters apart approach each other: the contact
    // is found only after a rebuild, and they bounce back (friction-free,
    // undamped: elastic, e = 1 to Verlet's accuracy).
    Sample sample = testing::two_disks(4.0, false);
    sample.particles.vx = {0.01, -0.01};
    Parameters p = testing::quiet_parameters();
    p.contact.damping_ratio = 0.0;
    p.loading.swelling_rate = 0.0;
    p.integration.end_time = 400.0;
    Simulation simulation(sample, p);
    const RunResult result = simulation.run();
    EXPECT_GT(result.neighbour_list_builds, 1u);
    const Particles &q = simulation.system().particles;
    // 1e-3: energy of an impact resolved by Verlet at a tenth of the
    // critical step is kept to (w dt)^2 / 8 ~ 1e-3 while in contact, and
    // exactly after it.
    EXPECT_NEAR(q.vx[0], -0.01, 1e-5);
    EXPECT_NEAR(q.vx[1], 0.01, 1e-5);
  }
} // namespace swellcheck::dem
