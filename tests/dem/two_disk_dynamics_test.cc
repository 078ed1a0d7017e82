// Unit tests of the dynamics of two disks against closed forms: damped
// normal oscillation, restitution, the critical time step and its guard,
// and the exact diameter update.
#include "dem/simulation.h"
#include "dem/swelling.h"
#include "dem/time_step.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <gsl/gsl_poly.h>

#include <cmath>
#include <string>

namespace swellcheck::dem
{
  namespace
  {
    /// Two bonded unit disks compressed by d0 along x, released at rest.
    Sample compressed_pair(const double d0)
    {
      Sample sample = testing::two_disks();
      sample.particles.x[1] -= d0;
      return sample;
    }

    /// Normal displacement of a damped linear oscillator released at rest.
    double damped_displacement(const double d0, const double omega, const double z, const double t)
    {
      const double omega_d = omega * std::sqrt(1.0 - z * z);
      return d0 * std::exp(-z * omega * t) *
             (std::cos(omega_d * t) + z / std::sqrt(1.0 - z * z) * std::sin(omega_d * t));
    }
  } // namespace

  TEST(TwoDiskDynamics, DampedNormalOscillationMatchesTheAnalyticSolution)
  {
    const double d0 = 1e-4, z = 0.1;
    Parameters p = testing::quiet_parameters();
    p.contact.damping_ratio = z;
    p.loading.swelling_rate = 0.0;
    p.integration.time_step_fraction = 0.02;
    p.integration.end_time = 30.0;
    for (int k = 1; k <= 60; ++k)
      p.integration.snapshot_times.push_back(0.5 * k);
    Simulation simulation(compressed_pair(d0), p);
    const RunResult result = simulation.run();
    const double mass = M_PI / 4.0;
    const double omega = std::sqrt(p.contact.normal_stiffness / (0.5 * mass));
    const double h = result.time_step;
    double worst = 0.0;
    for (const Snapshot &snap : result.snapshots)
      {
        const double d = 1.0 - (snap.particles.x[1] - snap.particles.x[0]);
        worst = std::max(worst, std::fabs(d - damped_displacement(d0, omega, z, snap.time)));
      }
    // Verlet's phase error is (omega h)^2 omega t / 24 per unit amplitude;
    // here omega h ~ 0.02 and omega t <= 68, and the bound is twice that
    // estimate. A damping evaluated with the half-step velocities (lagging
    // by h/2) fails it: tried, it gives 3.6e-7 against a bound of 1.6e-7.
    const double estimate = (omega * h) * (omega * h) * omega * 30.0 / 24.0 * d0;
    EXPECT_LT(worst, 2.0 * estimate) << "omega h = " << omega * h;
    EXPECT_GT(worst, 0.0);
  }

  TEST(TwoDiskDynamics, RestitutionCoefficientMatchesTheSpringDashpot)
  {
    // Two unbonded disks collide head-on; e = exp(-pi z / sqrt(1 - z^2)).
    for (const double z : {0.05, 0.3})
      {
        Sample sample = testing::two_disks(1.0 + 1e-3, false);
        const double v0 = 1e-3;
        sample.particles.vx = {v0, -v0};
        Parameters p = testing::quiet_parameters();
        p.contact.damping_ratio = z;
        p.contact.friction = 0.0;
        p.loading.swelling_rate = 0.0;
        p.integration.time_step_fraction = 0.01;
        p.integration.end_time = 10.0; // contact lasts pi / omega_d ~ 2
        Simulation simulation(sample, p);
        simulation.run();
        const Particles &q = simulation.system().particles;
        const double e = (q.vx[1] - q.vx[0]) / (2.0 * v0);
        const double expected = std::exp(-M_PI * z / std::sqrt(1.0 - z * z));
        // The contact opens and closes between steps: an O(omega dt) error
        // in the contact time, omega dt ~ 1e-2 here, so 1e-2 relative.
        EXPECT_NEAR(e, expected, 1e-2 * expected) << "z = " << z;
      }
  }

  TEST(CriticalTimeStep, BoundForTwoBondedDisksIsTheSumOfTheirModes)
  {
    System s = testing::system_of(testing::two_disks());
    ContactParameters c;
    const double m = M_PI / 4.0, inertia = m / 8.0, arm = 0.5;
    const double expected = c.normal_stiffness * 2.0 / m +
                            c.tangential_stiffness * (2.0 / m + 2.0 * arm * arm / inertia) +
                            c.rotational_stiffness * 2.0 / inertia;
    EXPECT_NEAR(frequency_bounds(s, c).stiffness, expected, 1e-14 * expected);
    // The damping rate bound: 2 z times the sum of the three frequencies.
    const double gamma = 2.0 * c.damping_ratio *
                         (std::sqrt(c.normal_stiffness * 2.0 / m) +
                          std::sqrt(c.tangential_stiffness * (2.0 / m + 2.0 * arm * arm / inertia)) +
                          std::sqrt(c.rotational_stiffness * 2.0 / inertia));
    EXPECT_NEAR(frequency_bounds(s, c).damping, gamma, 1e-14 * gamma);
    // The root of (w dt / 2)^2 + gamma dt = 1.
    const double dt = critical_time_step(s, c);
    EXPECT_NEAR(0.25 * expected * dt * dt + gamma * dt, 1.0, 1e-14);
  }

  namespace
  {
    // Spectral radius of one step of the integrator on x'' = -x - 2 z x'
    // (w = 1) with step h, written out independently of dem/: half kick,
    // drift, the damping on the predicted velocity v+ + h/2 a, half kick.
    double amplification_radius(const double h, const double z)
    {
      double m[3][3]; // m[row][column], state (x, v, a)
      for (int column = 0; column < 3; ++column)
        {
          const double x = column == 0, v = column == 1, a = column == 2;
          const double half = v + 0.5 * h * a, x1 = x + h * half;
          const double a1 = -x1 - 2.0 * z * (half + 0.5 * h * a);
          m[0][column] = x1;
          m[1][column] = half + 0.5 * h * a1;
          m[2][column] = a1;
        }
      // lambda^3 - trace lambda^2 + minors lambda - det = 0
      const double trace  = m[0][0] + m[1][1] + m[2][2];
      const double minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] -
                            m[0][2] * m[2][0] + m[1][1] * m[2][2] - m[1][2] * m[2][1];
      const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      const double coefficients[4] = {-det, minors, -trace, 1.0};
      double       roots[6];
      gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
      gsl_poly_complex_solve(coefficients, 4, w, roots);
      gsl_poly_complex_workspace_free(w);
      double radius = 0.0;
      for (int k = 0; k < 3; ++k)
        radius = std::max(radius, std::hypot(roots[2 * k], roots[2 * k + 1]));
      return radius;
    }
  } // namespace

  TEST(CriticalTimeStep, ClosedFormIsTheAmplificationMatrixLimit)
  {
    // h(z) = 2 (sqrt(1 + 4 z^2) - 2 z) is where the spectral radius of the
    // scheme's amplification matrix crosses 1.
    for (const double z : {0.0, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9})
      {
        const double h = stable_step_frequency_product(z);
        EXPECT_NEAR(h, 2.0 * (std::sqrt(1.0 + 4.0 * z * z) - 2.0 * z), 1e-14) << z;
        EXPECT_LE(amplification_radius(0.999 * h, z), 1.0 + 1e-9) << z;
        EXPECT_GT(amplification_radius(1.001 * h, z), 1.0 + 1e-6) << z;
      }
  }

  TEST(CriticalTimeStep, IsExactForTheNormalModeAtEveryDampingAndInstabilityIsDetected)
  {
    // With only the normal spring, the bound is the pair's exact normal
    // frequency, and the critical step h(z)/w of the scheme (damping on the
    // predicted velocity) its exact limit: just below it the run is stable,
    // just above it Verlet diverges and the run stops with
    // NumericalInstability. (The textbook limit 2 (sqrt(1 + z^2) - z) / w is
    // 31% too large at z = 0.3.)
    for (const double z : {0.0, 0.1, 0.3, 0.7})
      {
        SCOPED_TRACE("damping ratio " + std::to_string(z));
        Parameters p = testing::quiet_parameters();
        p.contact.tangential_stiffness = 0.0;
        p.contact.rotational_stiffness = 0.0;
        p.contact.damping_ratio = z;
        p.contact.normal_yield_force = 1e9;
        p.loading.swelling_rate = 0.0;
        p.integration.allow_unstable_time_step = true;
        p.integration.end_time = 2000.0;
        p.integration.time_step_fraction = 0.98;
        {
          Simulation stable(compressed_pair(1e-4), p);
          EXPECT_NO_THROW(stable.run());
        }
        p.integration.time_step_fraction = 1.02;
        Simulation unstable(compressed_pair(1e-4), p);
        try
          {
            unstable.run();
            ADD_FAILURE() << "an unstable run returned results";
          }
        catch (const NumericalInstability &error)
          {
            EXPECT_NE(std::string(error.what()).find("numerical instability"), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find("time step fraction"), std::string::npos) << error.what();
          }
      }
    EXPECT_EQ(stable_step_frequency_product(0.0), 2.0);
    EXPECT_LT(stable_step_frequency_product(0.3), 2.0 * (std::sqrt(1.09) - 0.3));
  }

  TEST(CriticalTimeStep, FractionAboveOneIsRefusedUnlessForced)
  {
    Parameters p = testing::quiet_parameters();
    p.integration.time_step_fraction = 1.5;
    try
      {
        Simulation simulation(compressed_pair(1e-4), p);
        FAIL() << "a time step above the critical one was accepted";
      }
    catch (const std::invalid_argument &error)
      {
        const std::string message = error.what();
        EXPECT_NE(message.find("time step fraction = 1.5 exceeds 1"), std::string::npos) << message;
        EXPECT_NE(message.find("allow unstable time step"), std::string::npos) << message;
      }
    p.integration.time_step_fraction = -0.1;
    EXPECT_THROW(Simulation(compressed_pair(1e-4), p), std::invalid_argument);
    p.integration.time_step_fraction = 1.5;
    p.integration.allow_unstable_time_step = true;
    EXPECT_NO_THROW(Simulation(compressed_pair(1e-4), p));
  }

  TEST(CriticalTimeStep, ForcedUnstableRunEndingOnItsFirstBreakIsStoppedToo)
  {
    // A diverging run breaks a bond within a few steps; with the first break
    // as its end it would end there, before its energy has grown tenfold
    // (fraction 3: step 15, fraction 5: step 6). The balance catches it.
    for (const double fraction : {3.0, 5.0})
      {
        Parameters p = testing::quiet_parameters();
        p.loading.swelling_rate                = 1e-4;
        p.integration.allow_unstable_time_step = true;
        p.integration.time_step_fraction       = fraction;
        p.integration.end_time                 = 1e4;
        p.integration.end_condition            = EndCondition::first_break;
        Simulation simulation(testing::lattice(61, 1.2), p);
        EXPECT_THROW(simulation.run(), NumericalInstability) << "fraction " << fraction;
      }
    // Up to the critical step the same run ends on its first break.
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate         = 1e-4;
    p.integration.time_step_fraction = 1.0;
    p.integration.end_time          = 1e4;
    p.integration.end_condition     = EndCondition::first_break;
    Simulation simulation(testing::lattice(61, 1.2), p);
    EXPECT_FALSE(simulation.run().breaks.empty());
  }

  TEST(CriticalTimeStep, ForcedUnstableLatticeRunStopsWithAClearError)
  {
    Sample sample = testing::lattice(61, 1.2);
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 1e-4;
    p.integration.allow_unstable_time_step = true;
    p.integration.time_step_fraction = 5.0;
    p.integration.end_time = 1e4;
    // Not the first break: a diverging run breaks bonds within a few steps
    // and would end there; the instability must be caught all the same.
    p.integration.end_condition = EndCondition::end_time;
    Simulation simulation(sample, p);
    EXPECT_THROW(simulation.run(), NumericalInstability);
  }

  TEST(Swelling, DiameterFollowsTheExponentialOfTheRateExactly)
  {
    Sample sample = testing::lattice(19);
    Parameters p = testing::quiet_parameters();
    p.loading.field = SwellingField::uniform;
    p.loading.swelling_rate = 1e-3;
    p.integration.end_time = 50.0;
    Simulation simulation(sample, p);
    const RunResult result = simulation.run();
    const Particles &q = simulation.system().particles;
    const double t = result.steps * result.time_step;
    for (std::size_t k = 0; k < q.size(); ++k)
      {
        // exp(s dt)^n against exp(s n dt): n round-offs of 1e-16, n < 1e4.
        EXPECT_NEAR(q.diameter[k], std::exp(p.loading.swelling_rate * t), 1e-12);
        // Mass follows the diameter by default: m ~ D^2, I ~ D^4.
        EXPECT_NEAR(q.mass[k], M_PI / 4.0 * q.diameter[k] * q.diameter[k], 1e-12);
        EXPECT_NEAR(q.inertia[k], q.mass[k] * q.diameter[k] * q.diameter[k] / 8.0, 1e-12);
      }
  }

  TEST(Swelling, GradientAndSingleParticleRates)
  {
    Sample sample = testing::lattice(37);
    const SwellingFrame frame{sample.centre_x, sample.centre_y, sample.initial_radius};
    LoadingParameters loading;
    loading.swelling_rate = 2e-3;
    std::vector<double> rates;
    loading.field = SwellingField::gradient;
    compute_swelling_rates(sample.particles, loading, frame, 0, rates);
    for (std::size_t k = 0; k < rates.size(); ++k)
      EXPECT_NEAR(rates[k],
                  2e-3 * std::hypot(sample.particles.x[k] - frame.centre_x, sample.particles.y[k] - frame.centre_y) /
                    frame.initial_radius,
                  1e-18);
    loading.field = SwellingField::single_particle;
    const std::size_t chosen = nearest_particle(sample.particles, frame.centre_x, frame.centre_y);
    EXPECT_LT(std::hypot(sample.particles.x[chosen] - frame.centre_x, sample.particles.y[chosen] - frame.centre_y),
              0.5);
    compute_swelling_rates(sample.particles, loading, frame, chosen, rates);
    for (std::size_t k = 0; k < rates.size(); ++k)
      EXPECT_EQ(rates[k], k == chosen ? 2e-3 : 0.0);
  }
} // namespace swellcheck::dem
