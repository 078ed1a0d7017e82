// Cracks as connected clusters of broken bonds, on hand-made break lists
// whose clusters, fronts, main crack and arms are known.
#include "compare/crack_clusters.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::compare
{
  namespace
  {
    /// A break of the bond (i, j) at time t, at (x, y) in a sample of radius 10.
    BreakEvent bond(const double t, const std::uint64_t i, const std::uint64_t j, const double x,
                    const double y)
    {
      BreakEvent b;
      b.time     = t;
      b.first    = i;
      b.second   = j;
      b.position = {x, y};
      b.r_over_R = std::hypot(x, y) / 10.0;
      return b;
    }

    const CrackGeometry swelling{true, 0.3, 1.0};
    const CrackGeometry shrinkage{false, 0.7, 1.0};
  } // namespace

  TEST(CrackClusters, ScatteredBreaksElsewhereAreOtherClusters)
  {
    // A crack from the centre along +x (consecutive bonds share a
    // particle) that runs 0.1 of the radius, and an edge break of two other
    // particles at t = 2.5: the farthest-break rule of main before this
    // test gave an advance of 0.9, which passed crack.propagation_r_over_R
    // (>= 0.2); the main crack's is 0.1, which fails it.
    const std::vector<BreakEvent> breaks = {bond(1.0, 1, 2, 0.5, 0.0), bond(2.0, 2, 3, 1.0, 0.0),
                                            bond(2.5, 50, 51, 9.5, 0.0), bond(3.0, 3, 4, 1.5, 0.0)};
    const auto cracks = analyse_cracks(breaks, {}, {true, 0.3, 1.0, 3.0});
    ASSERT_EQ(cracks.front.size(), 4u);
    EXPECT_EQ(cracks.front[2].cluster, 1u);
    EXPECT_EQ(cracks.front[2].clusters, 2u);
    EXPECT_EQ(cracks.front[3].cluster, 0u);
    EXPECT_DOUBLE_EQ(cracks.front[3].r_over_R, 0.15);
    EXPECT_EQ(cracks.front[3].breaks, 3u);
    ASSERT_EQ(cracks.clusters.size(), 2u);
    EXPECT_EQ(cracks.clusters[0].breaks.size(), 3u);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].advance, 0.1);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].reach, 1.0);
    EXPECT_EQ(cracks.main, 0u);
    EXPECT_DOUBLE_EQ(cracks.clusters[1].r_over_R_min, 0.95);
  }

  TEST(CrackClusters, BondedNeighboursInTheReferenceStateJoinBreaksAcrossAPore)
  {
    // Breaks (1,2) and (3,4) share no particle, but 2 and 3 were bonded:
    // one crack. Without that bond, two.
    const std::vector<BreakEvent> breaks = {bond(1.0, 1, 2, 0.5, 0.0), bond(2.0, 3, 4, 2.0, 0.0)};
    EXPECT_EQ(analyse_cracks(breaks, {}, swelling).clusters.size(), 2u);
    std::vector<ContactForce> reference(2);
    reference[0].first = 2, reference[0].second = 3, reference[0].bonded = true;
    reference[1].first = 1, reference[1].second = 4, reference[1].bonded = false; // a touch, no bond
    const auto neighbours = bond_neighbours(reference);
    EXPECT_EQ(neighbours.count(1), 0u);
    const auto cracks = analyse_cracks(breaks, neighbours, swelling);
    ASSERT_EQ(cracks.clusters.size(), 1u);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].advance, 0.15);
  }

  TEST(CrackClusters, ABridgingBreakMergesTwoClusters)
  {
    // An edge crack grows first, then one break joins it to the central
    // one: from then on it is one cluster, with the central crack's start.
    const std::vector<BreakEvent> breaks = {bond(1.0, 1, 2, 0.5, 0.0), bond(2.0, 7, 8, 8.0, 0.0),
                                            bond(3.0, 8, 9, 9.0, 0.0), bond(4.0, 2, 7, 4.0, 0.0)};
    const auto cracks = analyse_cracks(breaks, {}, swelling);
    EXPECT_EQ(cracks.front[2].clusters, 2u);
    EXPECT_DOUBLE_EQ(cracks.front[2].r_over_R, 0.9); // the edge crack's own front
    EXPECT_DOUBLE_EQ(cracks.front[3].r_over_R, 0.9);
    EXPECT_EQ(cracks.front[3].breaks, 4u);
    EXPECT_EQ(cracks.front[3].clusters, 1u);
    ASSERT_EQ(cracks.clusters.size(), 1u);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].first_r_over_R, 0.05);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].advance, 0.85);
  }

  TEST(CrackClusters, TheMainCrackStartsInTheZoneAndRunsFarthest)
  {
    // Shrinkage: a lone first break at the edge, then a crack from the edge
    // inward, and a crack that starts inside the sample (outside the zone)
    // and runs further: the main crack is the second.
    const std::vector<BreakEvent> breaks = {
      bond(1.0, 1, 2, 9.5, 0.0),   bond(2.0, 10, 11, 0.0, 9.0), bond(3.0, 11, 12, 0.0, 7.0),
      bond(4.0, 12, 13, 0.0, 5.0), bond(5.0, 20, 21, -6.0, 0.0), bond(6.0, 21, 22, -1.0, 0.0)};
    const auto cracks = analyse_cracks(breaks, {}, shrinkage);
    ASSERT_EQ(cracks.clusters.size(), 3u);
    EXPECT_EQ(cracks.clusters[0].breaks.size(), 1u);
    EXPECT_DOUBLE_EQ(cracks.clusters[0].advance, 0.0);
    EXPECT_EQ(cracks.main, 1u);
    EXPECT_DOUBLE_EQ(cracks.clusters[1].advance, 0.4);
    EXPECT_DOUBLE_EQ(cracks.clusters[2].advance, 0.5); // farther, but not from the edge
    // The same breaks read as swelling: the only cluster started at
    // r/R <= 0.3 is none of them.
    EXPECT_EQ(analyse_cracks(breaks, {}, swelling).main, CrackAnalysis::none);
  }

  TEST(CrackClusters, ACrackStartedNearTheFirstBreakPastAGapIsTheFailuresToo)
  {
    // Swelling, as one 1133-disk seed of paper-swelling: a lone first
    // break at r/R 0.28, and the crack that runs out starts 2.2 away at
    // r/R 0.34, outside the initiation zone but inside the failure zone.
    const std::vector<BreakEvent> breaks = {bond(1.0, 1, 2, 2.8, 0.0), bond(2.0, 10, 11, 2.8, 2.2),
                                            bond(3.0, 11, 12, 5.0, 3.0), bond(4.0, 12, 13, 8.0, 3.0)};
    CrackGeometry geometry = swelling;
    EXPECT_EQ(analyse_cracks(breaks, {}, geometry).main, 0u); // only the lone break is in the zone
    geometry.failure_zone_radius = 3.0;
    const auto cracks = analyse_cracks(breaks, {}, geometry);
    ASSERT_EQ(cracks.main, 1u);
    EXPECT_NEAR(cracks.clusters[1].advance, std::hypot(8.0, 3.0) / 10.0 - std::hypot(2.8, 2.2) / 10.0, 1e-12);
  }

  TEST(CrackClusters, ArmsCountTheRadialCracksLeavingTheStart)
  {
    // A star of three arms of three bonds each from a central particle 0,
    // each arm a chain of particles; arm radius 1.2 cuts the first bond of
    // each arm off, and with it the arms' connection.
    std::vector<BreakEvent> breaks;
    std::uint64_t           next = 1;
    double                  t    = 1.0;
    for (int arm = 0; arm < 3; ++arm)
      {
        const double  angle = 2.0 * M_PI * arm / 3.0;
        std::uint64_t from  = 0;
        for (int k = 0; k < 3; ++k)
          {
            const double r = 0.5 + k;
            breaks.push_back(bond(t, from, next, r * std::cos(angle), r * std::sin(angle)));
            from = next++;
            t += 1.0;
          }
      }
    const auto star = analyse_cracks(breaks, {}, {true, 0.3, 1.2});
    ASSERT_EQ(star.clusters.size(), 1u);
    EXPECT_EQ(star.clusters[0].arms, 3u);
    // A straight crack through its start has two arms; one that never
    // left the start's neighbourhood none.
    const std::vector<BreakEvent> line = {bond(1.0, 1, 2, 0.0, 0.0), bond(2.0, 2, 3, 1.0, 0.0),
                                          bond(3.0, 3, 4, 2.0, 0.0), bond(4.0, 1, 5, -1.0, 0.0),
                                          bond(5.0, 5, 6, -2.0, 0.0)};
    EXPECT_EQ(analyse_cracks(line, {}, {true, 0.3, 1.5}).clusters[0].arms, 2u);
    EXPECT_EQ(analyse_cracks(line, {}, {true, 0.3, 5.0}).clusters[0].arms, 0u);
  }

  TEST(CrackClusters, NoBreaksNoCracks)
  {
    const auto none = analyse_cracks({}, {}, swelling);
    EXPECT_TRUE(none.front.empty());
    EXPECT_TRUE(none.clusters.empty());
    EXPECT_EQ(none.main, CrackAnalysis::none);
  }
} // namespace swellcheck::compare
