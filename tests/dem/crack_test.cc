// Property test of the paper's crack patterns: swelling cracks the sample
// first at the centre, shrinkage first at the edge, and the crack_through
// end condition stops when a crack joins centre and edge.
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

namespace swellcheck::dem
{
  TEST(Cracks, SwellingStartsAtTheCentreShrinkageAtTheEdge)
  {
    for (const double alpha : {1e-5, -1e-5})
      {
        Parameters p = testing::quiet_parameters();
        p.loading.swelling_rate = alpha;
        p.integration.end_time = 5000.0;
        p.integration.end_condition = EndCondition::crack_through;
        Simulation simulation(testing::lattice(127, 1.2, 1), p);
        const RunResult result = simulation.run();
        ASSERT_GE(result.breaks.size(), 2u);
        EXPECT_EQ(result.stop_reason, StopReason::crack_through) << "alpha " << alpha;
        const double first = result.breaks.front().r_over_R;
        // Centre: the inner fifth of the radius; edge: the outer third (the
        // outermost contacts sit at r/R ~ 0.8 in a 7-radius sample).
        if (alpha > 0)
          EXPECT_LT(first, 0.2) << "swelling crack starts at r/R = " << first;
        else
          EXPECT_GT(first, 0.67) << "shrinkage crack starts at r/R = " << first;
        // The first failures are tensile.
        EXPECT_EQ(result.breaks.front().dominant, YieldTerm::normal);
        EXPECT_LT(result.breaks.front().normal_force, 0.0);
      }
  }
} // namespace swellcheck::dem
