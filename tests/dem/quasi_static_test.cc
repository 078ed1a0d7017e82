// The quasi-static method (Integration/method = quasi-static,
// dem/network_solver.h, dem/simulation_quasi_static.cc): its equilibria, its
// breaks located on the yield surface, its homothety, and the dynamic DEM's
// convergence to it as the swelling rate vanishes.
#include "dem/network_solver.h"
#include "dem/simulation.h"
#include "dem/threads.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    Parameters quasi_static(const double alpha, const double end_time, const double load_step)
    {
      Parameters p = testing::quiet_parameters();
      p.integration.method    = IntegrationMethod::quasi_static;
      p.integration.end_time  = end_time;
      p.integration.load_step = load_step;
      p.loading.swelling_rate = alpha;
      p.loading.mass_follows_diameter = false;
      return p;
    }

    void unbreakable(Parameters &p)
    {
      p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 1e3;
      p.integration.equilibrium_tolerance = 1e-15; // of f_n^y: 1e-12 in force
    }

    double largest_unbalanced_force(const System &s)
    {
      double largest = 0.0;
      for (std::size_t k = 0; k < s.particles.size(); ++k)
        largest = std::max({largest, std::abs(s.loads.fx[k]), std::abs(s.loads.fy[k]),
                            std::abs(s.loads.torque[k]) / (0.5 * s.particles.diameter[k])});
      return largest;
    }
  } // namespace

  TEST(NetworkSolver, DisplacedDisksReturnToTheBondedReferenceState)
  {
    // The reference state of a bonded lattice is force-free: disks moved
    // and turned off it come back to it, up to a rigid motion.
    const Sample sample = testing::lattice(200, 1.2, 2);
    System s = testing::system_of(sample);
    const ContactParameters c;
    NeighbourGrid grid(0.1);
    const std::vector<std::size_t> moved = {3, 50, 120};
    for (const std::size_t k : moved)
      {
        s.particles.x[k] += 2e-4;
        s.particles.y[k] -= 1e-4;
        s.particles.rotation[k] += 3e-4;
      }
    NetworkSolver solver(c, 1e-12);
    solver.equilibrate(s, grid);
    EXPECT_LE(largest_unbalanced_force(s), 1e-12);
    // Each disk's displacement from the reference, less the best-fitting
    // rigid motion (the solver keeps the centroid and mean rotation of its
    // steps, not of the perturbation).
    const std::size_t n = s.particles.size();
    double cx = 0.0, cy = 0.0, mean_x = 0.0, mean_y = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      {
        cx += sample.particles.x[k] / double(n);
        cy += sample.particles.y[k] / double(n);
        mean_x += (s.particles.x[k] - sample.particles.x[k]) / double(n);
        mean_y += (s.particles.y[k] - sample.particles.y[k]) / double(n);
      }
    double moment = 0.0, inertia = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      {
        const double rx = sample.particles.x[k] - cx, ry = sample.particles.y[k] - cy;
        moment += rx * (s.particles.y[k] - sample.particles.y[k] - mean_y) -
                  ry * (s.particles.x[k] - sample.particles.x[k] - mean_x);
        inertia += rx * rx + ry * ry;
      }
    const double turn = moment / inertia;
    double largest = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      {
        const double rx = sample.particles.x[k] - cx, ry = sample.particles.y[k] - cy;
        largest = std::max({largest, std::abs(s.particles.x[k] - sample.particles.x[k] - mean_x + turn * ry),
                            std::abs(s.particles.y[k] - sample.particles.y[k] - mean_y - turn * rx),
                            std::abs(s.particles.rotation[k] - sample.particles.rotation[k] - turn)});
      }
    EXPECT_LT(largest, 1e-9);
    EXPECT_GE(solver.statistics().newton_iterations, 1u);
    EXPECT_LE(solver.statistics().newton_iterations, 5u) << "Newton steps on the exact stiffness of the reference";
  }

  TEST(QuasiStatic, AUniformSwellingLoadsNoBondAndIsAHomothetyAboutTheCentreOfMass)
  {
    // A homothety acts on no bond (bonds.h): every equilibrium of a
    // uniformly swelling sample is force-free, its radius R0 exp(alpha t).
    // Control: the gradient field, with the same alpha, does load the bonds.
    const Sample sample = testing::lattice(200, 1.2, 4);
    for (const SwellingField field : {SwellingField::uniform, SwellingField::gradient})
      {
        Parameters p = quasi_static(1e-5, 500.0, 50.0);
        unbreakable(p);
        p.loading.field = field;
        Simulation simulation(sample, p);
        const RunResult result = simulation.run();
        const double largest = testing::extremes(result.final_state.contacts).largest();
        const double growth = result.final_state.radius / sample.initial_radius;
        if (field == SwellingField::uniform)
          {
            // The solver's tolerance is 1e-12 in forces.
            EXPECT_LT(largest, 1e-11) << "uniform field";
            // A homothety about the centre of mass, which the steps keep
            // (as the dynamics do): every centre at c + exp(alpha t) (x0 - c).
            const Particles &p0 = sample.particles;
            double mass = 0.0, cx = 0.0, cy = 0.0;
            for (std::size_t k = 0; k < p0.size(); ++k)
              {
                mass += p0.mass[k];
                cx += p0.mass[k] * p0.x[k];
                cy += p0.mass[k] * p0.y[k];
              }
            cx /= mass;
            cy /= mass;
            const double factor = std::exp(1e-5 * 500.0);
            double off = 0.0;
            for (std::size_t k = 0; k < p0.size(); ++k)
              off = std::max({off, std::abs(result.final_state.particles.x[k] - cx - factor * (p0.x[k] - cx)),
                              std::abs(result.final_state.particles.y[k] - cy - factor * (p0.y[k] - cy))});
            EXPECT_LT(off, 1e-10);
            // R is measured about the sample's centre, 1e-3 from the centre of mass.
            EXPECT_NEAR(growth, factor, 1e-6);
          }
        else
          EXPECT_GT(largest, 1e-5) << "gradient field";
      }
  }

  TEST(QuasiStatic, EveryLoadIsAnEquilibriumAndTheFirstBreakLiesOnTheYieldSurface)
  {
    // Weak bonds: the network breaks. The first break is located inside its
    // load increment (not on the grid of loads), with its bond on the yield
    // surface to 1e-10; the breaks of its avalanche are at the same load,
    // each at or beyond the surface when it broke.
    const Sample sample = testing::lattice(300, 1.2, 1);
    Parameters p = quasi_static(1e-5, 500.0, 50.0);
    p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 5e-4;
    Simulation simulation(sample, p);
    const RunResult result = simulation.run();
    ASSERT_GE(result.breaks.size(), 2u);
    const BreakRecord &first = result.breaks.front();
    EXPECT_GE(first.zeta, 0.0);
    EXPECT_LE(first.zeta, 1e-10);
    const double on_grid = first.time / p.integration.load_step;
    EXPECT_GT(std::abs(on_grid - std::round(on_grid)), 1e-6) << "the break is located, not left at a load";
    for (const BreakRecord &b : result.breaks)
      EXPECT_GE(b.zeta, -1e-12);
    // Every series row is an equilibrium: the net loads are the residuals.
    for (const SeriesRow &row : result.series)
      {
        EXPECT_EQ(row.kinetic_energy, 0.0);
        EXPECT_LT(std::abs(row.net_force_x), 1e-9 * p.contact.normal_yield_force * double(sample.particles.size()));
      }
    // The solver's own record.
    EXPECT_GT(result.equilibrium.solves, result.steps);
    EXPECT_GE(result.equilibrium.factorisations, 1u);
    EXPECT_EQ(to_string(result.stop_reason), "end time") << result.stop_detail;
    std::printf("%zu breaks, first at t = %.10g, stopped at t = %g\n", result.breaks.size(), first.time,
                result.final_state.time);
  }

  TEST(QuasiStatic, StoppedAtTheFirstBreakItEndsAtThatLoadWithNoBondBeyondItsSurface)
  {
    // The run of the test above, stopped at its first break: it ends at
    // the located load with the bonds at their surface there broken (the
    // whole run's first break first), before the avalanche that the
    // network's re-solve sets off, and with every intact bond inside its
    // surface. (Stopped after the first break's re-solve, it left bonds
    // beyond their surface, which the state's evaluation then broke: a
    // 100000-disk sample's run threw on it.)
    const Sample sample = testing::lattice(300, 1.2, 1);
    Parameters p = quasi_static(1e-5, 500.0, 50.0);
    p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 5e-4;
    const RunResult whole = Simulation(sample, p).run();
    p.integration.end_condition = EndCondition::first_break;
    const RunResult stopped = Simulation(sample, p).run();
    EXPECT_EQ(to_string(stopped.stop_reason), "first break") << stopped.stop_detail;
    std::size_t at_first_load = 0;
    for (const BreakRecord &b : whole.breaks)
      at_first_load += b.time == whole.breaks.front().time ? 1 : 0;
    ASSERT_GE(at_first_load, 2u) << "an avalanche at the first load, as the 100000-disk sample had";
    ASSERT_GE(stopped.breaks.size(), 1u);
    EXPECT_LT(stopped.breaks.size(), at_first_load) << "not the avalanche";
    EXPECT_EQ(stopped.breaks.front().particle_i, whole.breaks.front().particle_i);
    EXPECT_EQ(stopped.breaks.front().particle_j, whole.breaks.front().particle_j);
    for (const BreakRecord &b : stopped.breaks)
      {
        EXPECT_EQ(b.time, whole.breaks.front().time);
        EXPECT_GE(b.zeta, -1e-12);
      }
    EXPECT_EQ(stopped.final_state.time, whole.breaks.front().time);
    for (const ContactRecord &c : stopped.final_state.contacts)
      if (c.bonded)
        {
          EXPECT_LT(c.zeta, 0.0);
        }
    std::printf("first load: %zu breaks in the whole run, %zu at its surface together\n", at_first_load,
                stopped.breaks.size());
  }

  TEST(QuasiStatic, ARunWhoseEquilibriumCannotBeFoundEndsAtItsLastOne)
  {
    // A tolerance below round-off: no equilibrium can be found after the
    // first load, so the run ends at t = 0, its last equilibrium, and says why.
    const Sample sample = testing::lattice(100, 1.2, 1);
    Parameters p = quasi_static(1e-5, 100.0, 50.0);
    p.integration.equilibrium_tolerance = 1e-15;
    Simulation simulation(sample, p);
    const RunResult result = simulation.run();
    EXPECT_EQ(to_string(result.stop_reason), "equilibrium lost");
    EXPECT_NE(result.stop_detail.find("no equilibrium after t = 0"), std::string::npos) << result.stop_detail;
    EXPECT_EQ(result.final_state.time, 0.0);
    EXPECT_LT(testing::extremes(result.final_state.contacts).largest(), 1e-15); // the reference state
  }

  TEST(QuasiStatic, TheSameBitsOnOneAndTwoThreads)
  {
    const Sample sample = testing::lattice(3200, 1.2, 3);
    ASSERT_GE(sample.particles.size(), parallel_threshold);
    Parameters p = quasi_static(1e-5, 150.0, 50.0);
    p.contact.normal_yield_force = p.contact.tangential_yield_force = p.contact.yield_moment = 4e-4;
    std::vector<RunResult> runs;
    for (const unsigned threads : {1u, 2u})
      {
        set_thread_count(threads);
        Simulation simulation(sample, p);
        runs.push_back(simulation.run());
      }
    set_thread_count(0);
    ASSERT_GT(runs[0].breaks.size(), 0u) << "the run is meant to go through breaks";
    std::printf("%zu breaks, %lu equilibria, %lu Newton iterations, %lu CG iterations, %lu factorisations "
                "(%g s), %lu halvings, %lu relaxations\n",
                runs[0].breaks.size(), (unsigned long)runs[0].equilibrium.solves,
                (unsigned long)runs[0].equilibrium.newton_iterations, (unsigned long)runs[0].equilibrium.linear_iterations,
                (unsigned long)runs[0].equilibrium.factorisations, runs[0].equilibrium.factorisation_s,
                (unsigned long)runs[0].equilibrium.halvings, (unsigned long)runs[0].equilibrium.relaxations);
    ASSERT_EQ(runs[0].breaks.size(), runs[1].breaks.size());
    for (std::size_t k = 0; k < runs[0].breaks.size(); ++k)
      {
        EXPECT_EQ(std::memcmp(&runs[0].breaks[k].time, &runs[1].breaks[k].time, sizeof(double)), 0);
        EXPECT_EQ(runs[0].breaks[k].particle_i, runs[1].breaks[k].particle_i);
        EXPECT_EQ(runs[0].breaks[k].particle_j, runs[1].breaks[k].particle_j);
      }
    const ParticleSnapshot &a = runs[0].final_state.particles, &b = runs[1].final_state.particles;
    ASSERT_EQ(a.x.size(), b.x.size());
    EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.y.data(), b.y.data(), a.y.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.rotation.data(), b.rotation.data(), a.rotation.size() * sizeof(double)), 0);
  }
} // namespace swellcheck::dem
