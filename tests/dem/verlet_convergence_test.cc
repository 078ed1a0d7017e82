// Convergence tests: observed orders from three fixed step sizes (time step
// fractions 0.2, 0.1, 0.05 of the critical step), asserted in a band around
// the theoretical order 2.
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    const std::vector<double> fractions{0.2, 0.1, 0.05};

    /// A 7-disk hexagon with random-looking initial velocities and spins.
    Sample moving_hexagon()
    {
      Sample sample = testing::lattice(7, 1.2, 21);
      for (std::size_t k = 0; k < sample.particles.size(); ++k)
        {
          sample.particles.vx[k] = 1e-3 * std::sin(1.3 * k + 0.2);
          sample.particles.vy[k] = 1e-3 * std::cos(0.9 * k + 0.5);
          sample.particles.omega[k] = 2e-3 * std::sin(2.1 * k + 1.0);
        }
      return sample;
    }

    Parameters undamped(const double fraction, const double end_time)
    {
      Parameters p = testing::quiet_parameters();
      p.contact.damping_ratio = 0.0;
      p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
      p.loading.swelling_rate = 0.0;
      p.integration.time_step_fraction = fraction;
      p.integration.end_time = end_time;
      p.integration.series_interval = 1;
      return p;
    }

    double observed_order(const double coarse_error, const double fine_error)
    {
      return std::log2(coarse_error / fine_error);
    }
  } // namespace

  TEST(VerletConvergence, NormalOscillationOfTwoDisksIsSecondOrder)
  {
    // Pure normal motion of two bonded disks is exactly linear:
    // d(t) = d0 cos(w t), w^2 = E_n / (m/2). Error at t = 20.
    const double d0 = 1e-4, t = 20.0;
    const double omega = std::sqrt(1.0 / (0.5 * M_PI / 4.0));
    std::vector<double> errors;
    for (const double fraction : fractions)
      {
        Sample sample = testing::two_disks();
        sample.particles.x[1] -= d0;
        Parameters p = undamped(fraction, t);
        p.integration.snapshot_times = {t};
        // Make t a whole number of steps: scale the fraction.
        Simulation probe(sample, p);
        const double steps = std::ceil(t / probe.time_step());
        p.integration.time_step_fraction = t / steps / probe.critical_time_step();
        Simulation simulation(sample, p);
        const RunResult result = simulation.run();
        const Particles &q = simulation.system().particles;
        const double d = 1.0 - (q.x[1] - q.x[0]);
        errors.push_back(std::fabs(d - d0 * std::cos(omega * result.steps * result.time_step)));
      }
    for (std::size_t k = 0; k + 1 < errors.size(); ++k)
      {
        const double order = observed_order(errors[k], errors[k + 1]);
        std::printf("two-disk oscillation: error %.3e -> %.3e, observed order %.3f\n", errors[k], errors[k + 1], order);
        EXPECT_GE(order, 1.9);
        EXPECT_LE(order, 2.1);
      }
  }

  TEST(VerletConvergence, TrajectoryOfABondedClusterIsSecondOrder)
  {
    // Translations and rotations together, nonlinear geometry: differences
    // between successive refinements, |y_h - y_h/2| / |y_h/2 - y_h/4|.
    const Sample sample = moving_hexagon();
    std::vector<std::vector<double>> states;
    Simulation probe(sample, undamped(fractions[0], 1.0));
    const double coarse = probe.time_step();
    const double end_time = 400 * coarse;
    for (const double fraction : fractions)
      {
        Parameters p = undamped(fraction, end_time);
        Simulation simulation(sample, p);
        simulation.run();
        const Particles &q = simulation.system().particles;
        std::vector<double> state;
        for (std::size_t k = 0; k < q.size(); ++k)
          state.insert(state.end(), {q.x[k], q.y[k], 0.5 * q.diameter[k] * q.rotation[k]});
        states.push_back(state);
      }
    const auto distance = [](const std::vector<double> &a, const std::vector<double> &b) {
      double sum = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k)
        sum += (a[k] - b[k]) * (a[k] - b[k]);
      return std::sqrt(sum);
    };
    const double e1 = distance(states[0], states[1]), e2 = distance(states[1], states[2]);
    const double order = observed_order(e1, e2);
    std::printf("hexagon trajectory: differences %.3e, %.3e, observed order %.3f\n", e1, e2, order);
    EXPECT_GE(order, 1.9);
    EXPECT_LE(order, 2.1);
  }

  TEST(VerletConvergence, EnergyErrorWithoutDampingIsSecondOrder)
  {
    // Largest |E(t) - E(0)| over a run, without damping or swelling.
    const Sample sample = moving_hexagon();
    std::vector<double> errors;
    for (const double fraction : fractions)
      {
        Simulation simulation(sample, undamped(fraction, 200.0));
        const RunResult result = simulation.run();
        double worst = 0.0;
        for (const SeriesRow &row : result.series)
          worst = std::max(worst, std::fabs(row.balance_residual));
        errors.push_back(worst);
      }
    for (std::size_t k = 0; k + 1 < errors.size(); ++k)
      {
        const double order = observed_order(errors[k], errors[k + 1]);
        std::printf("energy error: %.3e -> %.3e, observed order %.3f\n", errors[k], errors[k + 1], order);
        EXPECT_GE(order, 1.9);
        EXPECT_LE(order, 2.1);
      }
  }

  TEST(VerletConvergence, EnergyBalanceResidualWithSwellingAndDampingIsSecondOrder)
  {
    // The books (kinetic + elastic + dissipated - work of swelling -
    // added kinetic - E(0)) do not close to round-off: Verlet conserves a
    // shadow energy and the work and dissipation are trapezoidal sums. What
    // is asserted is that the residual is the integrator's O(dt^2), not a
    // bookkeeping error that stays as dt falls. Gradient swelling with
    // damping, no rupture, t = 100.
    std::vector<double> residuals;
    for (const double fraction : fractions)
      {
        Parameters p = testing::quiet_parameters();
        p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
        p.loading.swelling_rate = 1e-4;
        p.integration.time_step_fraction = fraction;
        p.integration.end_time = 100.0;
        Simulation simulation(testing::lattice(61, 1.2, 3), p);
        const RunResult result = simulation.run();
        residuals.push_back(std::fabs(result.series.back().balance_residual));
        // The residual is small against what went through the books.
        EXPECT_LT(residuals.back(), 1e-4 * result.series.back().work_of_swelling);
      }
    for (std::size_t k = 0; k + 1 < residuals.size(); ++k)
      {
        const double order = observed_order(residuals[k], residuals[k + 1]);
        std::printf("balance residual: %.3e -> %.3e, observed order %.3f\n", residuals[k], residuals[k + 1], order);
        EXPECT_GE(order, 1.9);
        EXPECT_LE(order, 2.1);
      }
  }
} // namespace swellcheck::dem
