// Property test of the paper's Fig. 2: one particle swells.
#include "dem/simulation.h"
#include "dem/swelling.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace swellcheck::dem
{
  namespace
  {
    std::map<std::pair<std::uint64_t, std::uint64_t>, double> normal_forces(const double alpha, const double t)
    {
      Parameters p = testing::quiet_parameters();
      p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
      p.loading.field = SwellingField::single_particle;
      p.loading.swelling_rate = alpha;
      p.integration.end_time = t;
      Simulation simulation(testing::lattice(127), p);
      const RunResult result = simulation.run();
      std::map<std::pair<std::uint64_t, std::uint64_t>, double> forces;
      for (const ContactRecord &c : result.final_state.contacts)
        forces[{std::min(c.particle_i, c.particle_j), std::max(c.particle_i, c.particle_j)}] = c.normal_force;
      return forces;
    }
  } // namespace

  TEST(SingleParticleSwelling, RadialContactsCompressTheRingPullsAndShrinkageInverts)
  {
    const double alpha = 5e-6, t = 200.0; // diameter change alpha t = 1e-3, quasi-static
    const Sample sample = testing::lattice(127);
    const std::uint64_t centre =
      sample.particles.id[nearest_particle(sample.particles, sample.centre_x, sample.centre_y)];
    std::set<std::uint64_t> neighbours;
    for (std::size_t k = 0; k < sample.bonds.size(); ++k)
      {
        const std::uint64_t a = sample.particles.id[sample.bonds.i[k]], b = sample.particles.id[sample.bonds.j[k]];
        if (a == centre)
          neighbours.insert(b);
        if (b == centre)
          neighbours.insert(a);
      }
    ASSERT_EQ(neighbours.size(), 6u);
    const auto swell = normal_forces(alpha, t);
    const auto shrink = normal_forces(-alpha, t);
    int radial = 0, ring = 0;
    double largest = 0.0;
    for (const auto &[pair, f] : swell)
      largest = std::max(largest, std::fabs(f));
    for (const auto &[pair, f] : swell)
      {
        const bool is_radial = pair.first == centre || pair.second == centre;
        const bool is_ring = neighbours.count(pair.first) && neighbours.count(pair.second);
        if (is_radial)
          {
            ++radial;
            EXPECT_GT(f, 0.0) << "radial contact " << pair.first << "-" << pair.second << " not compressive";
            EXPECT_LT(shrink.at(pair), 0.0);
          }
        if (is_ring)
          {
            ++ring;
            EXPECT_LT(f, 0.0) << "ring contact " << pair.first << "-" << pair.second << " not tensile";
            EXPECT_GT(shrink.at(pair), 0.0);
          }
        // Same pattern, every sign inverted: the response is linear up to
        // terms of the order of the strain (alpha t = 1e-3) times the
        // force; 3 alpha t of the largest force (observed: 1.0 alpha t).
        EXPECT_NEAR(shrink.at(pair), -f, 3.0 * alpha * t * largest) << pair.first << "-" << pair.second;
      }
    EXPECT_EQ(radial, 6);
    EXPECT_EQ(ring, 6);
  }
} // namespace swellcheck::dem
