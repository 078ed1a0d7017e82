// The uniform and single-particle checks on hand-made contact networks
// whose verdict is known.
#include "compare/field_checks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::compare
{
  namespace
  {
    // Particle 0 at the origin, six unit disks around it; bonds 0-k along
    // the radius with force `radial`, bonds k-(k+1) around it with `ring`.
    DemSnapshot hexagon(const double radial, const double ring)
    {
      DemSnapshot s;
      s.disks.push_back({0.0, 0.0, 1.0});
      s.ids.push_back(0);
      for (int k = 0; k < 6; ++k)
        {
          s.disks.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 1.0});
          s.ids.push_back(k + 1);
        }
      const auto bond = [&](const std::uint64_t a, const std::uint64_t b, const double f) {
        ContactForce c;
        const auto  &p = s.disks[a], &q = s.disks[b];
        c.first = a, c.second = b, c.bonded = true, c.normal_force = f;
        c.position = {0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
        c.lx = q.x - p.x, c.ly = q.y - p.y;
        s.contacts.push_back(c);
      };
      for (std::uint64_t k = 1; k <= 6; ++k)
        bond(0, k, radial);
      for (std::uint64_t k = 1; k <= 6; ++k)
        bond(k, k % 6 + 1, ring);
      return s;
    }
  } // namespace

  TEST(SingleParticleChecks, SwellingPatternPassesAndItsInverseFails)
  {
    const auto swelling = single_particle_checks(hexagon(1e-4, -2e-5), 0, 1e-4);
    EXPECT_TRUE(all_pass(swelling));
    EXPECT_NEAR(swelling[1].value, 0.2, 1e-12);
    // The shrinkage pattern judged as swelling fails both checks...
    const auto wrong = single_particle_checks(hexagon(-1e-4, 2e-5), 0, 1e-4);
    EXPECT_FALSE(wrong[0].pass);
    EXPECT_FALSE(wrong[1].pass);
    // ... and passes as shrinkage.
    EXPECT_TRUE(all_pass(single_particle_checks(hexagon(-1e-4, 2e-5), 0, -1e-4)));
    EXPECT_THROW(single_particle_checks(hexagon(1e-4, -2e-5), 99, 1e-4), std::invalid_argument);
  }

  TEST(UniformChecks, ForcesBeyondTheStartUpImpulseFail)
  {
    UniformFieldInput in;
    in.swelling_rate  = 1e-5;
    in.initial_radius = 10.0;
    in.youngs_modulus = 0.85; // c = 1 with density 1, solid fraction 0.85
    in.snapshots      = {hexagon(1e-5, -1e-5)};
    // Impulse rho c alpha R0 D_max = 0.85 * 1 * 1e-5 * 10 * 1 = 8.5e-5.
    const auto calm = uniform_field_checks(in);
    EXPECT_NEAR(calm[0].value, 1e-5 / 8.5e-5, 1e-12);
    EXPECT_TRUE(all_pass(calm));
    in.snapshots = {hexagon(5e-4, -1e-5)};
    EXPECT_FALSE(uniform_field_checks(in)[0].pass);
  }
} // namespace swellcheck::compare
