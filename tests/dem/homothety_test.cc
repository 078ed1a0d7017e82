// Property tests: a homothety (every position and diameter times one
// factor) acts on no contact, statically exactly and dynamically at the
// level of the inertial lag.
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swellcheck::dem
{
  TEST(Homothety, StaticScalingLeavesEveryActionAtZero)
  {
    // Polydisperse lattice (overlaps and gaps stored in the bonds), seeds
    // 1..3; scaled about an arbitrary point, then turned and shifted rigidly.
    for (const std::uint64_t seed : {1u, 2u, 3u})
      {
        const Sample sample = testing::lattice(200, 1.2, seed);
        const ContactParameters c;
        for (const double factor : {0.73, 1.0, 1.37})
          {
            System s = testing::system_of(sample);
            Particles &p = s.particles;
            const double ox = 3.1, oy = -2.7, turn = 0.4;
            for (std::size_t k = 0; k < p.size(); ++k)
              {
                const double x = ox + factor * (p.x[k] - ox), y = oy + factor * (p.y[k] - oy);
                p.x[k] = std::cos(turn) * x - std::sin(turn) * y + 5.0;
                p.y[k] = std::sin(turn) * x + std::cos(turn) * y - 1.0;
                p.rotation[k] += turn;
                p.diameter[k] *= factor;
              }
            const testing::ActionExtremes e = testing::extremes(testing::contact_records(s, c));
            // 1e-9 f_n^y (the bound): round-off of O(10) coordinates
            // times E_n is ~1e-15, i.e. 1e-12 f_n^y.
            EXPECT_LT(e.largest(), 1e-9 * c.normal_yield_force) << "seed " << seed << " factor " << factor;
          }
        // Control: diameters scaled without the positions do load the bonds.
        System s = testing::system_of(sample);
        for (double &d : s.particles.diameter)
          d *= 1.0 + 1e-6;
        EXPECT_GT(testing::extremes(testing::contact_records(s, c)).normal, 1e-7);
      }
  }

  namespace
  {
    struct FieldRun
    {
      double largest_action; ///< max |f_n|, |f_t|, |M| at the end
    };

    FieldRun run_field(const SwellingField field, const double alpha, const double end_time)
    {
      Parameters p = testing::quiet_parameters();
      // No rupture: this compares elastic actions.
      p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
      p.loading.field = field;
      p.loading.swelling_rate = alpha;
      p.integration.end_time = end_time;
      Simulation simulation(testing::lattice(61, 1.2, 5), p);
      const RunResult result = simulation.run();
      return {testing::extremes(result.final_state.contacts).largest()};
    }
  } // namespace

  TEST(Homothety, UniformFieldActsOnlyThroughInertia)
  {
    // The sample starts at rest, so a uniform swelling first excites a
    // transient (actions ~ alpha); contact damping removes it, and what is
    // left is the force that accelerates the homothetic expansion,
    // x ~ exp(alpha t): m alpha^2 r, i.e. actions ~ alpha^2. Observed on this
    // sample (61 disks, t = 1000, about 20 decay times of its slowest mode):
    // uniform ~5e-10, gradient ~3e-3 at alpha = 1e-5.
    const double t = 1000.0;
    for (const double alpha : {1e-5, -1e-5})
      {
        const FieldRun uniform  = run_field(SwellingField::uniform, alpha, t);
        const FieldRun gradient = run_field(SwellingField::gradient, alpha, t);
        EXPECT_LT(uniform.largest_action, 1e-3 * gradient.largest_action) << "alpha " << alpha;
      }
    // The residual falls with alpha as alpha^2 once the transient is gone.
    const double order = std::log2(run_field(SwellingField::uniform, 1e-5, t).largest_action /
                                   run_field(SwellingField::uniform, 5e-6, t).largest_action);
    std::printf("uniform-field residual: observed exponent in alpha %.3f (t = %g)\n", order, t);
    // 2 +- 0.2: the alpha^2 law, a band as for an observed order.
    EXPECT_NEAR(order, 2.0, 0.2);
  }

  TEST(Homothety, UniformFieldTransientIsProportionalToAlpha)
  {
    // Early on (t = 50, before the transient decays) the residual is the
    // response to the start from rest, linear in alpha.
    const double t = 50.0;
    const double order = std::log2(run_field(SwellingField::uniform, 1e-5, t).largest_action /
                                   run_field(SwellingField::uniform, 5e-6, t).largest_action);
    std::printf("uniform-field transient: observed exponent in alpha %.3f (t = %g)\n", order, t);
    EXPECT_NEAR(order, 1.0, 0.1); // linear response; band as for an observed order
  }
} // namespace swellcheck::dem
