// Property tests: action = reaction in every step (also in steps where
// bonds break), order independence of a whole run, independence of the
// quasi-static forces from mass_follows_diameter, and no energy growth with
// damping.
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swellcheck::dem
{
  namespace
  {
    Parameters breaking_parameters()
    {
      Parameters p = testing::quiet_parameters();
      p.loading.swelling_rate = 1e-4;
      p.integration.end_time = 200.0;
      p.integration.series_interval = 1;
      return p;
    }
  } // namespace

  TEST(Conservation, ActionEqualsReactionInEveryStepIncludingRuptures)
  {
    // Gradient swelling of a polydisperse sample until dozens of bonds have
    // broken (cf. CabanaPD issue 118); the net force and the net torque
    // about the centre are checked after every step.
    Parameters p = breaking_parameters();
    Simulation simulation(testing::lattice(127, 1.2, 11), p);
    const RunResult result = simulation.run();
    ASSERT_GT(result.breaks.size(), 10u) << "the test needs ruptures";
    std::uint64_t rupture_steps_checked = 0;
    for (const SeriesRow &row : result.series)
      {
        // Each of ~400 contact forces is added to two particles with
        // opposite signs; the sums cancel to round-off of the largest
        // forces, ~1e-16 each: 1e-13 of the sum of |force| is a margin of
        // ~100.
        const double scale = row.sum_force_magnitude + 1e-300;
        EXPECT_LT(std::fabs(row.net_force_x), 1e-13 * scale) << "step " << row.step;
        EXPECT_LT(std::fabs(row.net_force_y), 1e-13 * scale) << "step " << row.step;
        // Torques about the centre carry lever arms up to R ~ 7.
        EXPECT_LT(std::fabs(row.net_torque), 1e-13 * 10.0 * scale) << "step " << row.step;
      }
    for (const BreakRecord &b : result.breaks)
      rupture_steps_checked += std::any_of(result.series.begin(), result.series.end(),
                                           [&](const SeriesRow &row) { return row.step == b.step; });
    EXPECT_EQ(rupture_steps_checked, result.breaks.size());
    // The free sample keeps zero momentum (Verlet: exactly, to round-off).
    const Particles &q = simulation.system().particles;
    double px = 0.0, py = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < q.size(); ++k)
      {
        px += q.mass[k] * q.vx[k];
        py += q.mass[k] * q.vy[k];
        scale += q.mass[k] * std::hypot(q.vx[k], q.vy[k]);
      }
    // Mass follows the diameter here, at constant velocity: momentum is
    // then not exactly conserved; the added momentum is sum dm v, of order
    // (alpha t) times the momentum scale, and it cancels by symmetry only
    // statistically: 1e-2 of sum m|v|.
    EXPECT_LT(std::hypot(px, py), 1e-2 * scale);
  }

  TEST(Conservation, MomentumIsExactWithConstantMass)
  {
    Parameters p = breaking_parameters();
    p.loading.mass_follows_diameter = false;
    Simulation simulation(testing::lattice(127, 1.2, 11), p);
    const RunResult result = simulation.run();
    ASSERT_GT(result.breaks.size(), 10u);
    const Particles &q = simulation.system().particles;
    double px = 0.0, py = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < q.size(); ++k)
      {
        px += q.mass[k] * q.vx[k];
        py += q.mass[k] * q.vy[k];
        scale += q.mass[k] * std::hypot(q.vx[k], q.vy[k]);
      }
    // Round-off of 1e-16 per step and particle over ~5000 steps.
    EXPECT_LT(std::hypot(px, py), 1e-11 * scale);
  }

  TEST(Conservation, RunDoesNotDependOnTheOrderOfBondedParticles)
  {
    // LAMMPS issue 4945 at the level of a run: the same sample with every
    // bond stored as (j, i) follows the same trajectory and breaks the
    // same bonds.
    const Sample sample = testing::lattice(61, 1.2, 7);
    Sample swapped = sample;
    swapped.bonds = Bonds{};
    for (std::size_t k = 0; k < sample.bonds.size(); ++k)
      swapped.bonds.add(swapped.particles, sample.bonds.j[k], sample.bonds.i[k]);
    Parameters p = breaking_parameters();
    p.integration.end_time = 150.0;
    Simulation a(sample, p), b(swapped, p);
    const RunResult ra = a.run(), rb = b.run();
    ASSERT_GT(ra.breaks.size(), 0u);
    ASSERT_EQ(ra.breaks.size(), rb.breaks.size());
    for (std::size_t k = 0; k < ra.breaks.size(); ++k)
      {
        EXPECT_EQ(std::min(ra.breaks[k].particle_i, ra.breaks[k].particle_j),
                  std::min(rb.breaks[k].particle_i, rb.breaks[k].particle_j));
        EXPECT_EQ(ra.breaks[k].step, rb.breaks[k].step);
      }
    const Particles &qa = a.system().particles, &qb = b.system().particles;
    for (std::size_t k = 0; k < qa.size(); ++k)
      {
        // Round-off differences (1e-16) amplified by the dynamics over the
        // run; a real order dependence is of the order of the displacements
        // (1e-3).
        EXPECT_NEAR(qa.x[k], qb.x[k], 1e-9);
        EXPECT_NEAR(qa.y[k], qb.y[k], 1e-9);
      }
  }

  TEST(Conservation, QuasiStaticForcesDoNotDependOnMassFollowingDiameter)
  {
    // Gradient swelling, alpha t = 5e-3 over t = 500 (quasi-static: the
    // sample's slowest period is ~20). Masses differ by up to 2 alpha t = 1%
    // between the two runs; only the inertial part of the forces can feel
    // it. Observed difference: 3e-7 of the largest force; 1e-5 allows 30x
    // and stays 1000x below a 1% mass-dependent force.
    std::vector<ContactRecord> contacts[2];
    for (const bool follows : {false, true})
      {
        Parameters p = testing::quiet_parameters();
        p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
        p.loading.swelling_rate = 1e-5;
        p.loading.mass_follows_diameter = follows;
        p.integration.end_time = 500.0;
        Simulation simulation(testing::lattice(61, 1.2, 3), p);
        contacts[follows] = simulation.run().final_state.contacts;
      }
    ASSERT_EQ(contacts[0].size(), contacts[1].size());
    double largest = 0.0, difference = 0.0;
    for (std::size_t k = 0; k < contacts[0].size(); ++k)
      {
        largest = std::max(largest, std::fabs(contacts[0][k].normal_force));
        difference = std::max(difference, std::fabs(contacts[0][k].normal_force - contacts[1][k].normal_force));
      }
    ASSERT_GT(largest, 1e-4);
    EXPECT_LT(difference, 1e-5 * largest);
  }

  TEST(Conservation, MechanicalEnergyDoesNotGrowWithDamping)
  {
    // Random initial velocities (seed: sample 13), no swelling: with
    // damping the mechanical energy at the end is below its start, and it
    // never exceeds the start by more than Verlet's bounded energy error.
    Sample sample = testing::lattice(61, 1.2, 13);
    for (std::size_t k = 0; k < sample.particles.size(); ++k)
      {
        sample.particles.vx[k] = 1e-4 * std::sin(1.7 * k);
        sample.particles.vy[k] = 1e-4 * std::cos(2.3 * k);
        sample.particles.omega[k] = 1e-4 * std::sin(0.7 * k);
      }
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 0.0;
    p.integration.end_time = 100.0;
    p.integration.series_interval = 1;
    Simulation simulation(sample, p);
    const RunResult result = simulation.run();
    const double start = result.series.front().kinetic_energy + result.series.front().elastic_bond_energy;
    const auto mechanical = [](const SeriesRow &r) { return r.kinetic_energy + r.elastic_bond_energy + r.elastic_frictional_energy; };
    EXPECT_LT(mechanical(result.series.back()), 0.5 * start);
    // Verlet's energy error at a tenth of the critical step: (w dt)^2 / 8
    // <= 0.2^2 / 8 = 5e-3 of the energy.
    for (const SeriesRow &row : result.series)
      EXPECT_LT(mechanical(row), start * (1.0 + 5e-3)) << "step " << row.step;
    // The books close: what left the mechanical energy was dissipated.
    EXPECT_LT(std::fabs(result.series.back().balance_residual), 1e-2 * start);
  }
} // namespace swellcheck::dem

namespace swellcheck::dem
{
  TEST(Conservation, RupturesCreateNoEnergyEvenWhenTheDisksRoll)
  {
    // Bonds with the normal spring alone (E_t = E_gamma = 0) let the disks
    // roll, which turns the bonds' edge points off the line of centres. The
    // broken bond's contact takes its reference from the bond's unloaded
    // centre distance, so no rupture adds energy: undamped, the mechanical
    // energy stays at most the energy supplied. (With the reference of the
    // edge points, the kinetic energy reached 9 times the work of swelling
    // by t = 220 here.)
    Parameters p = testing::quiet_parameters();
    p.contact.damping_ratio        = 0.0;
    p.contact.tangential_stiffness = 0.0;
    p.contact.rotational_stiffness = 0.0;
    p.loading.swelling_rate        = 3e-5;
    p.integration.end_condition    = EndCondition::end_time;
    p.integration.end_time         = 400.0;
    p.integration.series_interval  = 50;
    Simulation      simulation(testing::lattice(127, 1.2, 5), p);
    const RunResult result = simulation.run();
    ASSERT_GT(result.breaks.size(), 20u) << "the test needs ruptures";
    for (const SeriesRow &row : result.series)
      {
        const double mechanical =
          row.kinetic_energy + row.elastic_bond_energy + row.elastic_frictional_energy;
        // Ruptures release energy (into released_by_breaking), never add it.
        EXPECT_LE(mechanical, row.work_of_swelling * (1.0 + 1e-2) + 1e-12) << "t = " << row.time;
        EXPECT_GE(row.released_by_breaking, -1e-12) << "t = " << row.time;
      }
  }
} // namespace swellcheck::dem
