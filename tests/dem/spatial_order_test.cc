// The Z-order of particles (dem/spatial_order.h): a permutation that keeps
// neighbours in the plane near each other in memory, and a reorder that
// moves every field with its particle.
#include "dem/spatial_order.h"

#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    // The mean distance in memory between the two ends of the lattice's bonds.
    double mean_bond_index_distance(const Sample &sample, const std::vector<std::size_t> &order)
    {
      std::vector<std::size_t> position(order.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        position[order[k]] = k;
      double sum = 0.0;
      for (std::size_t b = 0; b < sample.bonds.size(); ++b)
        sum += std::abs(double(position[sample.bonds.i[b]]) - double(position[sample.bonds.j[b]]));
      return sum / double(sample.bonds.size());
    }
  } // namespace

  TEST(SpatialOrder, ZOrderIsAPermutationThatKeepsNeighboursNear)
  {
    const Sample sample = testing::lattice(20000, 1.1);
    const auto   order  = z_order(sample.particles);
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> identity(order.size());
    std::iota(identity.begin(), identity.end(), std::size_t(0));
    ASSERT_EQ(sorted, identity);
    // Against a random order, where bonded disks are N/3 apart on average.
    std::vector<std::size_t> shuffled = identity;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
    const double z = mean_bond_index_distance(sample, order);
    const double r = mean_bond_index_distance(sample, shuffled);
    EXPECT_GT(r, 6000.0);
    EXPECT_LT(z, 0.02 * r) << "Z-order " << z << ", random " << r;
    // Deterministic.
    EXPECT_EQ(z_order(sample.particles), order);
  }

  TEST(SpatialOrder, ReorderedMovesEveryFieldWithItsParticle)
  {
    Particles p;
    for (int k = 0; k < 50; ++k)
      {
        p.add(1000 + k, std::cos(k), std::sin(3 * k), 1.0 + 0.01 * k, 1.0 + 0.1 * k);
        p.rotation.back() = 0.1 * k;
        p.vx.back()       = 0.2 * k;
        p.vy.back()       = 0.3 * k;
        p.omega.back()    = 0.4 * k;
      }
    const auto      order = z_order(p);
    const Particles q     = reordered(p, order);
    ASSERT_EQ(q.size(), p.size());
    for (std::size_t k = 0; k < q.size(); ++k)
      {
        const std::size_t from = order[k];
        EXPECT_EQ(q.id[k], p.id[from]);
        EXPECT_EQ(q.x[k], p.x[from]);
        EXPECT_EQ(q.y[k], p.y[from]);
        EXPECT_EQ(q.rotation[k], p.rotation[from]);
        EXPECT_EQ(q.vx[k], p.vx[from]);
        EXPECT_EQ(q.vy[k], p.vy[from]);
        EXPECT_EQ(q.omega[k], p.omega[from]);
        EXPECT_EQ(q.diameter[k], p.diameter[from]);
        EXPECT_EQ(q.mass[k], p.mass[from]);
        EXPECT_EQ(q.inertia[k], p.inertia[from]);
      }
    EXPECT_THROW(reordered(p, std::vector<std::size_t>(3, 0)), std::invalid_argument);
  }
} // namespace swellcheck::dem
