// Where the methods fail: past the finite-time blow-up of swelling, with a
// collapsing or exhausted step budget, with unsupported settings. Every
// failure is an exception with a message saying why and when.
#include "continuum/radial_fe_solver.h"
#include "continuum/solve_all.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swellcheck::continuum
{
  namespace
  {
    std::string failure_message(const std::function<void()> &run)
    {
      try
        {
          run();
        }
      catch (const std::runtime_error &error)
        {
          return error.what();
        }
      return "";
    }
  } // namespace

  TEST(Stability, FEStopsAtTheBlowUpOfSwelling)
  {
    Parameters p;
    p.end_time = 1.49 / p.swelling_rate; // paper's t* is 1.5 / alpha
    for (const auto integrator : {TimeIntegrator::arkode_explicit, TimeIntegrator::arkode_implicit,
                                  TimeIntegrator::ida})
      {
        p.integrator = integrator;
        const auto message = failure_message([&] { solve_radial_fe(p, {p.end_time}); });
        EXPECT_NE(message.find("blows up"), std::string::npos) << message;
        EXPECT_NE(message.find("at t = "), std::string::npos) << message;
      }
  }

  TEST(Stability, SolveAllRefusesAnEndTimePastTheBlowUp)
  {
    Parameters p;
    p.end_time = 2.0 / p.swelling_rate;
    const auto message = failure_message([&] { solve_all(p); });
    EXPECT_NE(message.find("blow-up"), std::string::npos) << message;
    // Shrinkage never blows up: the same end time is fine.
    p.swelling_rate = -p.swelling_rate;
    p.cost_study    = false;
    EXPECT_NO_THROW(solve_all(p));
  }

  TEST(Stability, ExhaustedStepBudgetIsAnError)
  {
    Parameters p;
    p.end_time           = 0.5 / p.swelling_rate;
    p.relative_tolerance = 1e-12;
    p.max_steps          = 3;
    const auto message = failure_message([&] { solve_radial_fe(p, {p.end_time}); });
    EXPECT_NE(message.find("ARKode stopped at t = "), std::string::npos) << message;
  }

  TEST(Stability, MinimumStepSizeStopsACollapsingStep)
  {
    // With a tolerance that needs steps far below the minimum, ARKode fails
    // its error test at the minimum step and the run stops (deal.II 9.4 does
    // not pass the minimum on; without ARKStepSetMinStep this run passed).
    Parameters p;
    p.end_time           = 0.5 / p.swelling_rate;
    p.relative_tolerance = 1e-12;
    p.absolute_tolerance = 1e-12;
    p.minimum_step_size  = p.end_time / 4.0;
    const auto message = failure_message([&] { solve_radial_fe(p, {p.end_time}); });
    EXPECT_NE(message.find("ARKode stopped at t = "), std::string::npos) << message;
    p.minimum_step_size = 0.0;
    EXPECT_NO_THROW(solve_radial_fe(p, {p.end_time}));
  }

  TEST(Stability, ImplicitNewtonFailureWithHugeFixedStepsIsAnError)
  {
    // One DIRK step over alpha t = 0.25: Newton-Krylov does not converge;
    // the run must stop, not loop or return a number.
    Parameters p;
    p.end_time        = 0.5 / p.swelling_rate;
    p.integrator      = TimeIntegrator::arkode_implicit;
    p.fixed_step_size = p.end_time / 2.0;
    p.element_degree  = 3;
    p.refinements     = 5;
    p.integrator_order = 2;
    const auto message = failure_message([&] { solve_radial_fe(p, {p.end_time}); });
    EXPECT_NE(message.find("ARKode stopped at t = "), std::string::npos) << message;
  }

  TEST(Stability, UnsupportedOrBadInputIsRejected)
  {
    Parameters p;
    p.integrator      = TimeIntegrator::ida;
    p.fixed_step_size = 1.0; // an ARKode setting
    EXPECT_THROW(solve_radial_fe(p, {1.0}), std::invalid_argument);
    p.fixed_step_size   = 0.0;
    p.minimum_step_size = 1e-3; // an ARKode setting too
    EXPECT_THROW(solve_radial_fe(p, {1.0}), std::invalid_argument);
    p = Parameters{};
    EXPECT_THROW(solve_radial_fe(p, {}), std::invalid_argument);
    EXPECT_THROW(solve_radial_fe(p, {2.0, 1.0}), std::invalid_argument);
    p.poisson_ratio = 0.7; // no material in plane strain (plane stress admits it)
    p.plane         = PlaneModel::plane_strain;
    EXPECT_THROW(solve_all(p), std::invalid_argument);
  }
} // namespace swellcheck::continuum
