// Sample preparation on a small (200-disk) sample: its statistics, the
// equilibrium it was reset in, the zero actions after the reset, and
// bit-for-bit determinism.
#include "dem/contact_forces.h"
#include "dem/records.h"
#include "dem/sample_preparation.h"
#include "dem/system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swellcheck::dem
{
  namespace
  {
    SampleParameters small_sample(const std::uint64_t seed = 1)
    {
      SampleParameters p;
      p.particles = 200;
      p.seed      = seed;
      return p;
    }

    // One preparation shared by the tests of this file (a few seconds).
    const PreparedSample &prepared()
    {
      static const PreparedSample sample =
        SamplePreparation(small_sample(), ContactParameters{}).run();
      return sample;
    }
  } // namespace

  TEST(SamplePreparation, StatisticsOfASmallSampleAreInTheExpectedRange)
  {
    const auto &s = prepared().statistics;
    EXPECT_EQ(s.n_particles, 200u);
    EXPECT_EQ(prepared().sample.particles.size(), 200u);
    // A disordered 2D packing of weakly polydisperse frictional disks
    // (mu = 0.1): random close packing of such disks lies at 0.82-0.86; the
    // band [0.80, 0.88] leaves room for the few hundred disks of this
    // sample. (The paper's 0.89 is beyond it: see the closing note.)
    EXPECT_GE(s.solid_fraction, 0.80);
    EXPECT_LE(s.solid_fraction, 0.88);
    // Bonded contacts per disk between the isostatic limits of rough (3) and
    // frictionless (4) disks, a little over 4 allowed for the
    // over-constrained dense spots; the cut edge lowers it.
    EXPECT_GE(s.coordination, 3.0);
    EXPECT_LE(s.coordination, 4.2);
    EXPECT_GE(s.coordination_without_rattlers, s.coordination);
    EXPECT_LT(s.rattlers, 20u); // under a tenth of the disks
    std::size_t counted = 0;
    for (const auto n : s.diameter_histogram_counts)
      counted += n;
    EXPECT_EQ(counted, 200u);
    EXPECT_GE(s.diameter_histogram_edges.front(), 1.0);
    EXPECT_LE(s.diameter_histogram_edges.back(), 1.2);
  }

  TEST(SamplePreparation, EveryStageStoppedOnItsCriterion)
  {
    const auto &r = prepared();
    ASSERT_EQ(r.stages.size(), 2u);
    EXPECT_EQ(r.stages[0].name, "compaction");
    EXPECT_LT(r.stages[0].unbalanced_ratio, 1e-3);
    EXPECT_EQ(r.stages[1].name, "relaxation");
    // The relaxed, bonded sample was in equilibrium when it was reset.
    EXPECT_LT(r.residual_unbalanced_ratio, 1e-4);
    EXPECT_GT(r.residual_unbalanced_ratio, 0.0);
  }

  TEST(SamplePreparation, AfterTheResetEveryContactCarriesZeroAction)
  {
    const Sample &sample = prepared().sample;
    System        system;
    system.particles = sample.particles;
    system.bonds     = sample.bonds;
    system.resize_work_arrays();
    ContactParameters contact;
    std::vector<BreakRecord>   breaks;
    std::vector<ContactRecord> records;
    evaluate_contacts(system, make_contact_law(contact), 0.0, 0.0, 0, breaks, &records);
    EXPECT_TRUE(breaks.empty());
    ASSERT_EQ(records.size(), sample.bonds.size()); // every touching pair is a bond
    // Round-off of the reference set in coordinates of order R0 ~ 10:
    // displacements of 1e-15 R0, forces of 1e-14 E_n; below 1e-9 f_n^y.
    const double bound = 1e-9 * contact.normal_yield_force;
    for (const auto &c : records)
      {
        EXPECT_TRUE(c.bonded);
        EXPECT_LT(std::abs(c.normal_force), bound);
        EXPECT_LT(std::abs(c.tangential_force), bound);
        EXPECT_LT(std::abs(c.moment), bound);
      }
    for (std::size_t k = 0; k < sample.particles.size(); ++k)
      {
        EXPECT_EQ(sample.particles.vx[k], 0.0);
        EXPECT_EQ(sample.particles.rotation[k], 0.0);
        EXPECT_LT(std::hypot(sample.particles.x[k], sample.particles.y[k]), sample.initial_radius);
      }
  }

  TEST(SamplePreparation, TheSameSeedGivesTheSameSampleBitForBit)
  {
    const PreparedSample again = SamplePreparation(small_sample(), ContactParameters{}).run();
    const auto &a = prepared().sample, &b = again.sample;
    EXPECT_EQ(a.particles.x, b.particles.x);
    EXPECT_EQ(a.particles.y, b.particles.y);
    EXPECT_EQ(a.particles.diameter, b.particles.diameter);
    EXPECT_EQ(a.bonds.i, b.bonds.i);
    EXPECT_EQ(a.bonds.j, b.bonds.j);
    EXPECT_EQ(a.bonds.arm_i_x, b.bonds.arm_i_x);
    EXPECT_EQ(a.initial_radius, b.initial_radius);
    const PreparedSample other = SamplePreparation(small_sample(2), ContactParameters{}).run();
    EXPECT_NE(a.particles.x, other.sample.particles.x);
  }

  TEST(SampleStatistics, SolidFractionAndCoordinationOfAKnownArrangement)
  {
    // Seven unit disks: one at the centre, six around it, touching, bonded
    // to the centre only: 6 bonds, coordination 12/7, no rattler.
    Sample s;
    s.particles.add(0, 0.0, 0.0, 1.0, 1.0);
    for (int k = 0; k < 6; ++k)
      s.particles.add(k + 1, std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 1.0, 1.0);
    for (std::uint32_t k = 1; k <= 6; ++k)
      s.bonds.add(s.particles, 0, k);
    s.initial_radius = 1.5;
    const auto st    = sample_statistics(s, 1);
    EXPECT_NEAR(st.coordination, 12.0 / 7.0, 1e-15);
    EXPECT_EQ(st.rattlers, 6u); // the outer six hold one bond each
    // Whole circle of radius 1.5 exactly covers the seven disks.
    EXPECT_NEAR(st.solid_fraction_whole, 7 * 0.25 / (1.5 * 1.5), 1e-12);
  }
} // namespace swellcheck::dem
