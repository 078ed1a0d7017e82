// Convergence of and to the quasi-static method: the dynamic DEM's actions
// tend to the quasi-static equilibrium's at the same load as the swelling
// rate vanishes (their difference is the inertial and viscous lag), and the
// quasi-static run's work of swelling converges at second order in the
// load step (the trapezoidal rule on dU/dD).
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    double observed_order(const double coarse_error, const double fine_error)
    {
      return std::log2(coarse_error / fine_error);
    }

    Parameters unbreakable_gradient(const IntegrationMethod method, const double alpha, const double end_time)
    {
      Parameters p = testing::quiet_parameters();
      p.integration.method             = method;
      p.integration.end_time           = end_time;
      p.integration.time_step_fraction = 0.5;
      p.integration.load_step          = end_time / 20.0;
      p.loading.swelling_rate          = alpha;
      p.loading.mass_follows_diameter  = false;
      p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
      // The equilibrium tolerance is a fraction of f_n^y: 1e-12 in force.
      p.integration.equilibrium_tolerance = 1e-15;
      return p;
    }
  } // namespace

  TEST(QuasiStaticConvergence, TheDynamicDemTendsToTheQuasiStaticEquilibriumAtFirstOrderInTheRate)
  {
    // The same load alpha t = 4e-3 reached at rates halving from 1.25e-6:
    // the largest difference of a bond's f_n between the dynamic run and
    // the quasi-static equilibrium, relative to the largest f_n. It is the
    // lag of the damped dynamics behind equilibrium, first order in alpha,
    // once the transient that the start from rest excites has decayed:
    // at faster rates the load is reached sooner, the transient dominates
    // and the difference falls much faster (observed: 3.9e-3, 3.9e-4,
    // 1.0e-5, 3.0e-6, 1.5e-6 from alpha = 1e-5 halving, orders 3.3, 5.2,
    // 1.8, 1.0).
    const Sample sample = testing::lattice(300, 1.2, 1);
    const double load = 4e-3;
    std::vector<double> errors;
    for (const double alpha : {1.25e-6, 6.25e-7, 3.125e-7})
      {
        const double t = load / alpha;
        Simulation dynamic(sample, unbreakable_gradient(IntegrationMethod::dynamic, alpha, t));
        const RunResult d = dynamic.run();
        // At the dynamic run's last time exactly (it ends on its first step
        // at or past t: a load 1e-5 off, which would floor the differences).
        Simulation quasi_static(
          sample, unbreakable_gradient(IntegrationMethod::quasi_static, alpha, d.final_state.time));
        const RunResult q = quasi_static.run();
        ASSERT_EQ(d.final_state.contacts.size(), q.final_state.contacts.size());
        double largest = 0.0, difference = 0.0;
        for (std::size_t k = 0; k < q.final_state.contacts.size(); ++k)
          {
            const ContactRecord &a = d.final_state.contacts[k], &b = q.final_state.contacts[k];
            ASSERT_EQ(a.particle_i, b.particle_i);
            ASSERT_EQ(a.particle_j, b.particle_j);
            if (!b.bonded)
              continue;
            largest = std::max(largest, std::abs(b.normal_force));
            difference = std::max(difference, std::abs(a.normal_force - b.normal_force));
          }
        errors.push_back(difference / largest);
        std::printf("alpha %g: t %g (dynamic %g), max |f_n| %g, dynamic - quasi-static %g of it\n", alpha, t,
                    d.final_state.time, largest, errors.back());
      }
    for (std::size_t k = 0; k + 1 < errors.size(); ++k)
      {
        const double order = observed_order(errors[k], errors[k + 1]);
        std::printf("observed order %g\n", order);
        EXPECT_GT(order, 0.8);
        EXPECT_LT(order, 1.3);
      }
    EXPECT_LT(errors.back(), 1e-5);
  }

  TEST(QuasiStaticConvergence, TheWorkOfSwellingIsSecondOrderInTheLoadStep)
  {
    // Elastic only: the energy stored equals the work of swelling, which
    // the trapezoidal rule integrates over each load increment; the balance
    // residual is its error.
    const Sample sample = testing::lattice(300, 1.2, 1);
    std::vector<double> residuals;
    for (const double step : {50.0, 25.0, 12.5})
      {
        Parameters p = unbreakable_gradient(IntegrationMethod::quasi_static, 1e-5, 400.0);
        p.integration.load_step = step;
        Simulation simulation(sample, p);
        const RunResult r = simulation.run();
        const SeriesRow &end = r.series.back();
        residuals.push_back(std::abs(end.balance_residual) / end.work_of_swelling);
        std::printf("load step %g: work %g, residual %g of it\n", step, end.work_of_swelling, residuals.back());
      }
    for (std::size_t k = 0; k + 1 < residuals.size(); ++k)
      {
        const double order = observed_order(residuals[k], residuals[k + 1]);
        std::printf("observed order %g\n", order);
        // Observed 2.00 and 2.02 from steps 50, 25, 12.5 (at an equilibrium
        // tolerance of 1e-12 in force: the default 1e-9 of f_n^y is 1e-6 in
        // force with these unbreakable bonds, and it floored the residual).
        EXPECT_GT(order, 1.8);
        EXPECT_LT(order, 2.3);
      }
  }
} // namespace swellcheck::dem
