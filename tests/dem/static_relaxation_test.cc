// Static relaxation with the background drag (dem/static_relaxation.h): the
// drag leaves the equilibrium where it is, and with it the preparation's
// relaxation grows with the sample's radius, not its area; and with the
// drag on the rigid motion, which ends an assembly's sloshing in a central
// field and moves no equilibrium either.
#include "dem/elastic_test.h"
#include "dem/sample_preparation.h"
#include "dem/static_relaxation.h"

#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    // The lattice strained by 1e-4 (isotropic) with its outer ring held, as
    // in the elastic test, and its interior disks displaced off the affine
    // state by up to 1e-4 (a lattice strained affinely is at equilibrium
    // already): its equilibrium is unique.
    struct StrainedLattice
    {
      System             system;
      RelaxationSettings settings;
    };

    StrainedLattice strained_lattice(const unsigned n, const double drag_rate)
    {
      const Sample    sample = testing::lattice(n, 1.1);
      StrainedLattice s;
      s.system = testing::system_of(sample);
      Particles &p = s.system.particles;
      for (std::size_t k = 0; k < p.size(); ++k)
        {
          if (std::hypot(p.x[k] - sample.centre_x, p.y[k] - sample.centre_y) >
              sample.initial_radius - 2.0)
            s.settings.held.push_back(std::uint32_t(k));
          else
            {
              p.x[k] += 1e-4 * std::sin(1.7 * double(k));
              p.y[k] += 1e-4 * std::cos(2.3 * double(k));
            }
          p.x[k] = sample.centre_x + 1.0001 * (p.x[k] - sample.centre_x);
          p.y[k] = sample.centre_y + 1.0001 * (p.y[k] - sample.centre_y);
        }
      s.settings.tolerance = 1e-9;
      s.settings.drag_rate = drag_rate;
      return s;
    }

    // The largest static unbalanced force on a free particle over the mean
    // normal contact force, evaluated afresh at rest: what the criterion is
    // meant to bound.
    double static_unbalanced_ratio(const StrainedLattice &run, const ContactLaw &law)
    {
      System s = run.system;
      std::fill(s.particles.vx.begin(), s.particles.vx.end(), 0.0);
      std::fill(s.particles.vy.begin(), s.particles.vy.end(), 0.0);
      std::fill(s.particles.omega.begin(), s.particles.omega.end(), 0.0);
      s.set_predicted_velocities_to_current();
      std::vector<BreakRecord>   breaks;
      std::vector<ContactRecord> records;
      evaluate_contacts(s, law, 0.0, 0.0, 0, breaks, &records);
      for (const std::uint32_t k : run.settings.held)
        s.loads.fx[k] = s.loads.fy[k] = s.loads.torque[k] = 0.0;
      return unbalanced_force_ratio(s.loads, records);
    }

    double drag_of(const unsigned n)
    {
      const Sample sample = testing::lattice(n, 1.1);
      return slow_mode_drag_rate(sample.particles, ContactParameters{}.normal_stiffness,
                                 sample.initial_radius);
    }
  } // namespace

  TEST(StaticRelaxation, SlowModeDragRateIsTwiceTheWaveSpeedOverTheRadius)
  {
    // Unit disks of density 1: m = pi / 4, c = sqrt(E_n / m).
    Particles p;
    p.add(0, 0.0, 0.0, 1.0, 1.0);
    p.add(1, 1.0, 0.0, 1.0, 1.0);
    const double pi = std::acos(-1.0);
    EXPECT_NEAR(slow_mode_drag_rate(p, 2.0, 10.0), 2.0 * std::sqrt(2.0 / (pi / 4)) / 10.0, 1e-15);
    EXPECT_THROW(slow_mode_drag_rate(p, 2.0, 0.0), std::invalid_argument);
  }

  TEST(StaticRelaxation, TheDragLeavesTheEquilibriumWhereItIs)
  {
    // Three runs to one equilibrium: without drag, with the slow-mode drag,
    // and heavily overdamped (10 times that rate), where the drag balances
    // most of the static force while the disks creep: a criterion that took
    // the drag into the loads would stop it early, far from equilibrium.
    const ContactParameters contact;
    const ContactLaw        law = make_contact_law(contact);
    StrainedLattice         runs[] = {strained_lattice(300, 0.0), strained_lattice(300, drag_of(300)),
                                      strained_lattice(300, 10.0 * drag_of(300))};
    const std::vector<double> held_x_before = [&] {
      std::vector<double> x;
      for (const std::uint32_t k : runs[0].settings.held)
        x.push_back(runs[0].system.particles.x[k]);
      return x;
    }();
    std::vector<RelaxationOutcome> outcomes;
    for (auto &run : runs)
      outcomes.push_back(relax_to_equilibrium(run.system, law, contact, run.settings, "test"));
    for (std::size_t r = 0; r < 3; ++r)
      {
        SCOPED_TRACE("run " + std::to_string(r));
        EXPECT_LT(outcomes[r].unbalanced_ratio, 1e-9);
        // At rest, without the contact damping's share of the last loads:
        // measured 0.7e-9 to 1.0e-9; with the drag inside the criterion the
        // overdamped run stops at 4.9e-8 (tried), so 5e-9 tells them apart.
        EXPECT_LT(static_unbalanced_ratio(runs[r], law), 5e-9);
        // Both stop within 1e-9 of the mean force of one equilibrium; the
        // strain moved the disks by up to 1e-3 (measured: 1.1e-12 apart for
        // the slow-mode drag).
        double largest = 0.0;
        const Particles &p = runs[r].system.particles, &q = runs[0].system.particles;
        for (std::size_t k = 0; k < p.size(); ++k)
          largest = std::max(largest, std::hypot(p.x[k] - q.x[k], p.y[k] - q.y[k]));
        EXPECT_LT(largest, 1e-9);
        // The held particles did not move.
        for (std::size_t m = 0; m < runs[r].settings.held.size(); ++m)
          EXPECT_EQ(p.x[runs[r].settings.held[m]], held_x_before[m]);
      }
    // The slow-mode drag got there in fewer steps (measured 3350 against
    // 50950), the overdamped one in more than it
    // (10300).
    EXPECT_LT(outcomes[1].steps, outcomes[0].steps);
    EXPECT_GT(outcomes[2].steps, outcomes[1].steps);
  }

  TEST(StaticRelaxation, HeldParticlesMovingAtTheStartStayWhereTheyAre)
  {
    // A held particle is held even if it came with a velocity: neither the
    // drag nor the contact damping moves it.
    StrainedLattice s = strained_lattice(300, drag_of(300));
    for (std::size_t k = 0; k < s.system.particles.size(); ++k)
      s.system.particles.vx[k] = 1e-3;
    std::vector<double> before;
    for (const std::uint32_t k : s.settings.held)
      before.push_back(s.system.particles.x[k]);
    const ContactParameters contact;
    relax_to_equilibrium(s.system, make_contact_law(contact), contact, s.settings, "moving");
    for (std::size_t m = 0; m < s.settings.held.size(); ++m)
      EXPECT_EQ(s.system.particles.x[s.settings.held[m]], before[m]);
  }

  TEST(StaticRelaxation, TheRigidMotionDragEndsTheSloshingInACentralFieldAndMovesNoEquilibrium)
  {
    // A bonded lattice in a central body force of constant magnitude g (the
    // compaction's), its centre 0.05 off the field's: as a whole it
    // oscillates about the centre at sqrt(g / R), a rigid mode the contact
    // damping does not reach, so without the drag it never comes to rest.
    // With the drag on the centre-of-mass velocity (critical for that mode)
    // it reaches the equilibrium that the lattice started on the centre
    // reaches (itself a little off its balance: the disks' sizes vary): the
    // drag is a uniform acceleration and moves no disk relative to the
    // others.
    const Sample            sample = testing::lattice(300, 1.1);
    const ContactParameters contact;
    const ContactLaw        law = make_contact_law(contact);
    const double            g   = 1e-4;
    const double            omega = std::sqrt(g / sample.initial_radius);
    const auto              run = [&](const double offset, const double rate, const std::uint64_t budget) {
      StrainedLattice s;
      s.system                            = testing::system_of(sample);
      s.settings.body_force               = g;
      s.settings.centre_x                 = sample.centre_x - offset;
      s.settings.centre_y                 = sample.centre_y;
      s.settings.tolerance                = 1e-6;
      s.settings.rigid_motion_drag_rate = rate;
      s.settings.step_budget              = budget;
      const RelaxationOutcome outcome = relax_to_equilibrium(s.system, law, contact, s.settings, "sloshing");
      return std::make_pair(std::move(s), outcome);
    };
    const auto [centred, centred_outcome] = run(0.0, 2.0 * omega, 400000);
    const auto [dragged, dragged_outcome] = run(0.05, 2.0 * omega, 400000);
    // The same equilibrium: the disks where the centred run's are, up to a
    // rigid motion (the centre of mass and the best-fitting rotation taken
    // out). Not relative to the field's centre: the assembly's place in the
    // field is its softest mode, restoring force M g delta / R, so the
    // criterion's residual of 1e-6 of the contact forces places it only to
    // about 1e-4; and its turn is a zero mode (the sloshing turned it by
    // 8e-7 before the drag stopped it). Measured: 7e-9 apart.
    const auto relative = [](const Particles &p) {
      double m = 0.0, x = 0.0, y = 0.0;
      for (std::size_t k = 0; k < p.size(); ++k)
        {
          m += p.mass[k];
          x += p.mass[k] * p.x[k];
          y += p.mass[k] * p.y[k];
        }
      std::vector<double> r;
      for (std::size_t k = 0; k < p.size(); ++k)
        {
          r.push_back(p.x[k] - x / m);
          r.push_back(p.y[k] - y / m);
        }
      return r;
    };
    const auto a = relative(centred.system.particles), b = relative(dragged.system.particles);
    double     cross = 0.0, dot = 0.0;
    for (std::size_t k = 0; k < a.size(); k += 2)
      {
        cross += a[k] * b[k + 1] - a[k + 1] * b[k];
        dot += a[k] * b[k] + a[k + 1] * b[k + 1];
      }
    const double turn = std::atan2(cross, dot), c = std::cos(turn), s = std::sin(turn);
    double       largest = 0.0;
    for (std::size_t k = 0; k < a.size(); k += 2)
      largest = std::max(largest, std::hypot(c * a[k] - s * a[k + 1] - b[k], s * a[k] + c * a[k + 1] - b[k + 1]));
    EXPECT_LT(largest, 1e-7) << "the offset was 0.05";
    // Red without the drag: five times the dragged run's steps do not end it.
    EXPECT_THROW(run(0.05, 0.0, 5 * dragged_outcome.steps), std::runtime_error);
    EXPECT_GT(dragged_outcome.steps, centred_outcome.steps);
  }

  TEST(StaticRelaxation, ANegativeDragRateIsRefusedByName)
  {
    StrainedLattice s = strained_lattice(30, -1.0);
    const ContactParameters contact;
    try
      {
        relax_to_equilibrium(s.system, make_contact_law(contact), contact, s.settings, "bad");
        FAIL() << "no error";
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find("drag_rate"), std::string::npos) << error.what();
      }
  }

  TEST(StaticRelaxation, PreparationRelaxationStepsGrowWithTheRadiusNotTheArea)
  {
    // Four times the disks, twice the radius: with the drag the relaxation's
    // steps grow about as R0 (measured 200 -> 800 disks: 1250 -> 2350, x1.9;
    // 1000 -> 4000: x1.6); with the contact damping alone they grow faster
    // (200 -> 800: 19350 -> 63050, x3.3, which fails here).
    const auto relaxation_steps = [](const unsigned n) {
      SampleParameters sample;
      sample.particles = n;
      const PreparedSample prepared = SamplePreparation(sample, ContactParameters{}).run();
      return double(prepared.stages.at(1).steps);
    };
    const double small = relaxation_steps(200), large = relaxation_steps(800);
    EXPECT_LT(large / small, 2.5) << small << " -> " << large << " steps";
  }
} // namespace swellcheck::dem

namespace swellcheck::dem
{
  TEST(LinearElasticTest, ALatticeUnderAHomogeneousStrainDeformsAffinelyWithItsAnalyticBondForces)
  {
    // A monodisperse triangular lattice with its boundary held at a
    // homogeneous strain e: by its symmetry the affine field is the
    // equilibrium (every disk's tangential forces act at one arm, so their
    // torques cancel), and every bond (the interior ones solved for, from
    // x = 0) carries f_n = -E_n L n.e.n and f_t = -E_t L t.e.n (compression
    // positive) and no moment. With polydisperse disks the same holds for a
    // dilation only (f_t = 0); under shear the unequal arms turn the disks
    // (measured: 1% of the forces), so that case is left out.
    SampleParameters parameters;
    parameters.particles = 400;
    parameters.diameter_ratio = 1.0;
    const Sample monodisperse = make_bonded_triangular_lattice(parameters);
    parameters.diameter_ratio = 1.2;
    const Sample            polydisperse = make_bonded_triangular_lattice(parameters);
    const ContactParameters contact;
    for (const auto &[sample, e] :
         {std::pair{&monodisperse, HomogeneousStrain{1e-4, 0.0, 1e-4}},
          std::pair{&monodisperse, HomogeneousStrain{1e-4, 0.0, -1e-4}},
          std::pair{&monodisperse, HomogeneousStrain{0.0, 2e-4, 0.0}},
          std::pair{&polydisperse, HomogeneousStrain{1e-4, 0.0, 1e-4}}})
      {
        const ElasticTestOutcome outcome = linear_strained_equilibrium(*sample, contact, e, 3.0);
        ASSERT_EQ(outcome.relaxation.contacts.size(), sample->bonds.size());
        EXPECT_GT(outcome.relaxation.steps, 0u);
        double largest = 0.0, worst = 0.0;
        for (const ContactRecord &c : outcome.relaxation.contacts)
          {
            const double L = std::hypot(c.branch_x, c.branch_y), nx = c.branch_x / L, ny = c.branch_y / L;
            const double en_x = e.xx * nx + e.xy * ny, en_y = e.xy * nx + e.yy * ny;
            const double f_n = -contact.normal_stiffness * L * (nx * en_x + ny * en_y);
            const double f_t = -contact.tangential_stiffness * L * (-ny * en_x + nx * en_y);
            largest = std::max({largest, std::abs(f_n), std::abs(f_t)});
            worst   = std::max({worst, std::abs(c.normal_force - f_n), std::abs(c.tangential_force - f_t),
                                std::abs(c.moment)});
          }
        EXPECT_GT(largest, 1e-5);
        // CG to a relative residual of 1e-12; 1e-9 of the largest force
        // leaves room for the lattice's condition number (~1e3).
        EXPECT_LT(worst, 1e-9 * largest) << "strain " << e.xx << ", " << e.xy << ", " << e.yy;
      }
  }
} // namespace swellcheck::dem
