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

  TEST(UnloadedChecks, ASampleAtRestPassesAndAnyMotionForceOrBreakFails)
  {
    // Three snapshots of the hexagon at rest (forces of the prepared state,
    // 1e-5, kept); each wrong model moves one thing.
    std::vector<DemSnapshot> rest(3, hexagon(1e-5, 2e-5));
    for (std::size_t k = 0; k < rest.size(); ++k)
      rest[k].time = 100.0 * k, rest[k].radius = 3.0;
    const double yield = 1e-3;
    EXPECT_TRUE(all_pass(unloaded_checks(rest, 0, yield)));
    // A bond broke.
    EXPECT_FALSE(unloaded_checks(rest, 1, yield)[0].pass);
    // The edge moved by 1e-8 of R (a drift the DEM must not have).
    auto moved = rest;
    moved[2].radius = 3.0 * (1.0 + 1e-8);
    const auto radius = unloaded_checks(moved, 0, yield)[1];
    EXPECT_FALSE(radius.pass);
    EXPECT_NEAR(radius.value, 1e-8, 1e-14);
    // One bond's force changed by 1e-10 (1e-7 of the yield force).
    auto loaded = rest;
    loaded[1].contacts[3].normal_force += 1e-10;
    const auto force = unloaded_checks(loaded, 0, yield)[2];
    EXPECT_FALSE(force.pass);
    EXPECT_NEAR(force.value, 1e-7, 1e-12);
    // A contact absent at t = 0 counts from zero force.
    auto fresh = rest;
    fresh[2].contacts.push_back(fresh[2].contacts[0]);
    fresh[2].contacts.back().first = 5, fresh[2].contacts.back().second = 9;
    EXPECT_FALSE(unloaded_checks(fresh, 0, yield)[2].pass);
    EXPECT_THROW(unloaded_checks({}, 0, yield), std::invalid_argument);
  }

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
