// Property test of the critical time step on networks: at fraction 1 of
// dem/time_step.h's critical step a bonded polydisperse sample is stable at
// every damping ratio while swelling breaks bonds and makes frictional
// contacts, with all three springs or the normal spring alone. With the
// pair's own limit h(z) / w_b instead, this sample went unstable at z = 0.5,
// 0.7 and 0.9 (fraction 1; at 0.7 and 0.9 already at 0.9). The normal spring
// alone lets the disks roll freely: before the broken bond's contact took
// its reference from the bond's unloaded centre distance
// (dem/frictional_contacts.h), its ruptures created energy and the runs were
// stopped at every time step.
#include "dem/numerical_instability.h"
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <string>

namespace swellcheck::dem
{
  TEST(CriticalTimeStep, FractionOneIsStableOnBondedNetworksAtEveryDamping)
  {
    for (const bool normal_only : {false, true})
      for (const double z : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9})
        {
          SCOPED_TRACE(std::string(normal_only ? "normal spring only" : "all springs") +
                       ", damping ratio " + std::to_string(z));
          Parameters p = testing::quiet_parameters();
          p.contact.damping_ratio = z;
          if (normal_only)
            p.contact.tangential_stiffness = p.contact.rotational_stiffness = 0.0;
          p.loading.swelling_rate           = 3e-5; // bonds break within the run
          p.integration.time_step_fraction  = 1.0;
          p.integration.end_condition       = EndCondition::end_time;
          p.integration.end_time            = 1000.0;
          Simulation simulation(testing::lattice(127, 1.2, 5), p);
          RunResult  result;
          EXPECT_NO_THROW(result = simulation.run());
          EXPECT_GT(result.final_state.step, 1000u) << "the run needs enough steps to diverge";
          EXPECT_FALSE(result.breaks.empty()) << "the run needs ruptures";
        }
  }
} // namespace swellcheck::dem
