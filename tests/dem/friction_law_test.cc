// Unit tests of the frictional contact (friction_law.h) between two disks.
#include "dem/contact_forces.h"
#include "dem/friction_law.h"
#include "dem/simulation.h"
#include "dem/time_step.h"
#include "dem/velocity_verlet.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::dem
{
  namespace
  {
    ContactParameters friction_parameters()
    {
      ContactParameters c;
      c.damping_ratio = 0.0;
      c.friction = 0.1;
      return c;
    }
  } // namespace

  TEST(FrictionLaw, RepulsionOnlyWhileOverlappingNoCohesion)
  {
    const FrictionLaw law{1.0, 0.5, 0.1};
    const FrictionalAction apart = evaluate_frictional_contact(-1e-3, -1.0, 1e-3, 0.0, 0.0, law);
    EXPECT_FALSE(apart.touching);
    EXPECT_EQ(apart.normal_force, 0.0);
    EXPECT_EQ(apart.tangential_force, 0.0);
    const FrictionalAction touching = evaluate_frictional_contact(2e-3, 0.0, 0.0, 0.0, 0.0, law);
    EXPECT_TRUE(touching.touching);
    EXPECT_DOUBLE_EQ(touching.normal_force, 2e-3);
  }

  TEST(FrictionLaw, BrokenContactSlidesAtMuTimesNormalForce)
  {
    // Two unbonded disks pressed to an overlap of 1e-3 (positions held);
    // j is moved tangentially at a constant velocity. The tangential force
    // grows as E_t times the displacement, then stays at mu f_n; the energy
    // lost to friction is what the cap removes from the spring.
    Sample sample = testing::two_disks(1.0 - 1e-3, false);
    System s = testing::system_of(sample);
    s.contacts.add(0, 1);
    const ContactParameters c = friction_parameters();
    const ContactLaw law = make_contact_law(c);
    const double f_n = c.normal_stiffness * 1e-3;
    const double dt = 1e-2, v = 1e-3;
    s.particles.vy[1] = v;
    std::vector<BreakRecord> breaks;
    double dissipated = 0.0, slid = 0.0;
    for (int k = 1; k <= 400; ++k)
      {
        s.particles.y[1] += v * dt;
        const ContactEvaluation e = evaluate_contacts(s, law, dt, k * dt, k, breaks);
        dissipated += e.friction_dissipation;
        // Displacement of j along t = (-n_y, n_x) seen from i.
        const double n_x = s.particles.x[1] / std::hypot(s.particles.x[1], s.particles.y[1]);
        const double n_y = s.particles.y[1] / std::hypot(s.particles.x[1], s.particles.y[1]);
        const double f_t = -s.loads.fx[1] * n_y + s.loads.fy[1] * n_x;
        const double f_normal = s.loads.fx[1] * n_x + s.loads.fy[1] * n_y;
        const double stick = c.tangential_stiffness * v * k * dt;
        if (stick < c.friction * f_normal)
          // Sticking: f_t = -E_t xi with xi the tangential travel (the
          // pair turns by < 4e-3 rad: 1e-6 relative of geometry).
          EXPECT_NEAR(f_t, -stick, 1e-6 * stick) << "step " << k;
        else
          {
            // Sliding at mu f_n, f_n changing only by the pair's turning.
            EXPECT_NEAR(std::fabs(f_t), c.friction * f_normal, 1e-12) << "step " << k;
            slid += v * dt;
          }
      }
    ASSERT_GT(slid, 0.0);
    // Dissipation = mu f_n x slip up to the spring's increment per step:
    // each sliding step books E_t (v dt)^2 / 2 more than mu f_n v dt; plus
    // the slip included in the first sliding step (< v dt).
    const double slip_work = c.friction * f_n * slid;
    EXPECT_NEAR(dissipated, slip_work, c.friction * f_n * v * dt + 400 * c.tangential_stiffness * v * dt * v * dt);
  }

  TEST(FrictionLaw, TangentialHistoryIsInStepWithThePositions)
  {
    // LAMMPS issue 4351: the history must advance with the velocities that
    // moved the positions in the same Verlet step. Two unbonded disks; i is
    // held (huge mass), j cannot turn (huge inertia: it would otherwise roll
    // around i) and is pressed onto i and pushed sideways by constant
    // external forces, so it accelerates and oscillates on the tangential
    // spring (mu = 100: it sticks). xi is compared at every step with the relative
    // tangential travel of the contact's material points computed from the
    // positions and rotations.
    System s = testing::system_of(testing::two_disks(1.0 - 1e-2, false));
    s.contacts.add(0, 1);
    s.particles.mass[0] = s.particles.inertia[0] = s.particles.inertia[1] = 1e30;
    ContactParameters c = friction_parameters();
    c.friction = 100.0;
    const ContactLaw law = make_contact_law(c);
    const double push_x = -c.normal_stiffness * 1e-2, push_y = 1e-4;
    const double dt = 0.05 * critical_time_step(s, c);
    std::vector<BreakRecord> breaks;
    const auto loads = [&](double step) {
      evaluate_contacts(s, law, step, 0.0, 0, breaks);
      s.loads.fx[1] += push_x;
      s.loads.fy[1] += push_y;
    };
    loads(0.0);
    double largest = 0.0, worst = 0.0, fastest = 0.0;
    for (int k = 0; k < 2000; ++k)
      {
        kick_and_drift(s, dt);
        loads(dt);
        finish_kick(s, dt);
        const Particles &q = s.particles;
        const double lx = q.x[1] - q.x[0], ly = q.y[1] - q.y[0], length = std::hypot(lx, ly);
        const double tx = -ly / length, ty = lx / length;
        const double arm = 0.5 - 0.5 * (1.0 - length);
        const double travel = (lx - (1.0 - 1e-2)) * tx + ly * ty - arm * (q.rotation[1] + q.rotation[0]);
        largest = std::max(largest, std::fabs(travel));
        fastest = std::max(fastest, std::fabs(q.vx[1] * tx + q.vy[1] * ty - arm * q.omega[1]));
        worst = std::max(worst, std::fabs(s.contacts.tangential_displacement[0] - travel));
      }
    ASSERT_EQ(breaks.size(), 0u);
    ASSERT_GT(largest, 1e-5); // it moved
    // The normal turns by ~travel/L ~ 1e-4 rad, so the geometric difference
    // between xi and the travel is ~1e-4 of it; 1e-3 is a margin of 10.
    EXPECT_LT(worst, 1e-3 * largest);
    // A history lagging by half a step would be off by up to v dt / 2.
    EXPECT_LT(worst, 0.1 * 0.5 * fastest * dt) << "v dt / 2 = " << 0.5 * fastest * dt;
  }
} // namespace swellcheck::dem
