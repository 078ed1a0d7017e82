// Unit tests of the bond law (bond_law.h) and of rupture on the yield
// surface (yield_surface.h), on two bonded disks with prescribed motion.
#include "dem/bond_law.h"
#include "dem/contact_forces.h"
#include "dem/series_expansions.h"
#include "dem/yield_surface.h"
#include "test_samples.h"

#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

namespace swellcheck::dem
{
  namespace
  {
    BondEnd end_of(const System &s, const std::size_t p, const std::size_t bond, const bool first)
    {
      const Particles &q = s.particles;
      return {q.x[p], q.y[p], std::cos(q.rotation[p]), std::sin(q.rotation[p]), q.rotation[p],
              0.5 * q.diameter[p],
              first ? s.bonds.arm_i_x[bond] : s.bonds.arm_j_x[bond],
              first ? s.bonds.arm_i_y[bond] : s.bonds.arm_j_y[bond]};
    }

    BondAction action_of(const System &s, const BondStiffness &k)
    {
      return evaluate_bond(end_of(s, s.bonds.i[0], 0, true), end_of(s, s.bonds.j[0], 0, false),
                           s.bonds.rotation_reference[0], k);
    }

    const BondStiffness stiffness{1.0, 0.5, 0.1};
  } // namespace

  TEST(BondLaw, NormalForceIsNormalStiffnessTimesNormalDisplacement)
  {
    // Along a pair at 37 degrees: moving j outwards by d is tension
    // f_n = -E_n d, inwards is compression f_n = +E_n d.
    for (const double d : {-2e-3, -1e-6, 1e-6, 2e-3})
      {
        Sample sample = testing::two_disks();
        const double angle = 37.0 * M_PI / 180.0;
        sample.particles.x[1] = std::cos(angle);
        sample.particles.y[1] = std::sin(angle);
        sample.bonds = Bonds{};
        sample.bonds.add(sample.particles, 0, 1);
        sample.particles.x[1] += d * std::cos(angle);
        sample.particles.y[1] += d * std::sin(angle);
        const System s = testing::system_of(sample);
        const BondAction a = action_of(s, stiffness);
        // 1e-12 relative: the displacement is formed from O(1) coordinates,
        // so round-off of ~1e-16 absolute is 1e-10 relative of d = 1e-6.
        EXPECT_NEAR(a.d_n, -d, 1e-12 * std::fabs(d) + 1e-15);
        EXPECT_NEAR(a.f_n, -stiffness.normal * d, 1e-12 * std::fabs(d) + 1e-15);
        EXPECT_NEAR(a.f_t, 0.0, 1e-15);
        EXPECT_DOUBLE_EQ(a.moment, 0.0);
        // The force on j is along n with magnitude |f_n|.
        EXPECT_NEAR(a.force_x, a.f_n * std::cos(angle), 1e-15);
        EXPECT_NEAR(a.force_y, a.f_n * std::sin(angle), 1e-15);
      }
  }

  TEST(BondLaw, TwistedBondGivesMomentRotationalStiffnessTimesGamma)
  {
    // Pure bending: theta_i = -gamma/2, theta_j = +gamma/2 and the centres
    // closed to 2R cos(gamma/2) keep both edge points together exactly.
    for (const double gamma : {-3e-3, 1e-4, 2e-2})
      {
        Sample sample = testing::two_disks();
        sample.particles.rotation[0] = -0.5 * gamma;
        sample.particles.rotation[1] = 0.5 * gamma;
        sample.particles.x[1] = std::cos(0.5 * gamma);
        const System s = testing::system_of(sample);
        const BondAction a = action_of(s, stiffness);
        EXPECT_NEAR(a.gamma, gamma, 1e-15);
        EXPECT_NEAR(a.moment, stiffness.rotational * gamma, 1e-16);
        // Edge points coincide: no force to round-off of O(1) coordinates.
        EXPECT_NEAR(a.f_n, 0.0, 1e-15);
        EXPECT_NEAR(a.f_t, 0.0, 1e-15);
        // The moment acts with opposite signs on the two disks.
        EXPECT_NEAR(a.torque_i, a.moment, 1e-15);
        EXPECT_NEAR(a.torque_j, -a.moment, 1e-15);
      }
  }

  TEST(BondLaw, ActionsDoNotDependOnTheOrderOfTheParticles)
  {
    // LAMMPS issue 4945: the same bond stored as (i, j) and as (j, i) must
    // exert the same force and torque on each particle. Random
    // polydisperse pairs with random overlaps, rotations and motions;
    // printed seed 4945.
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), 4945);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(rng.get()); };
    for (int trial = 0; trial < 100; ++trial)
      {
        Particles p;
        p.add(7, uniform(-1, 1), uniform(-1, 1), uniform(0.8, 1.2), 1.0);
        const double angle = uniform(-M_PI, M_PI);
        const double distance = 0.5 * p.diameter[0] + uniform(0.4, 0.6);
        p.add(3, p.x[0] + distance * std::cos(angle), p.y[0] + distance * std::sin(angle), uniform(0.8, 1.2), 1.0);
        p.rotation = {uniform(-3, 3), uniform(-3, 3)};
        Bonds forward, backward;
        forward.add(p, 0, 1);
        backward.add(p, 1, 0);
        for (std::size_t k = 0; k < 2; ++k)
          {
            p.x[k] += uniform(-1e-3, 1e-3);
            p.y[k] += uniform(-1e-3, 1e-3);
            p.rotation[k] += uniform(-1e-2, 1e-2);
            p.diameter[k] *= 1.0 + uniform(-1e-3, 1e-3);
          }
        System a, b;
        a.particles = b.particles = p;
        a.bonds = forward;
        b.bonds = backward;
        a.resize_work_arrays();
        b.resize_work_arrays();
        for (std::size_t k = 0; k < 2; ++k)
          {
            a.particles.vx[k] = a.vx_predicted[k] = b.vx_predicted[k] = uniform(-1e-2, 1e-2);
            a.particles.vy[k] = a.vy_predicted[k] = b.vy_predicted[k] = uniform(-1e-2, 1e-2);
            a.omega_predicted[k] = b.omega_predicted[k] = uniform(-1e-2, 1e-2);
            a.swelling_rate[k] = b.swelling_rate[k] = uniform(-1e-3, 1e-3);
          }
        ContactParameters c;
        c.normal_yield_force = c.tangential_yield_force = c.yield_moment = 1e9; // no rupture
        std::vector<BreakRecord> breaks;
        const ContactEvaluation ea = evaluate_contacts(a, make_contact_law(c), 0.0, 0.0, 0, breaks);
        const ContactEvaluation eb = evaluate_contacts(b, make_contact_law(c), 0.0, 0.0, 0, breaks);
        ASSERT_GT(std::fabs(a.loads.fx[0]) + std::fabs(a.loads.fy[0]), 1e-5); // the bond is loaded
        // The two orders run the same formulas with exchanged roles; they
        // differ by round-off only. Delta (~1e-3) is formed from O(1)
        // coordinates, so its absolute round-off is ~1e-16 and forces
        // (stiffness <= 1) differ by ~1e-16 absolute: 1e-14 is a margin of 100.
        for (std::size_t k = 0; k < 2; ++k)
          {
            EXPECT_NEAR(a.loads.fx[k], b.loads.fx[k], 1e-14) << "trial " << trial;
            EXPECT_NEAR(a.loads.fy[k], b.loads.fy[k], 1e-14) << "trial " << trial;
            EXPECT_NEAR(a.loads.torque[k], b.loads.torque[k], 1e-14) << "trial " << trial;
            EXPECT_NEAR(a.loads.energy_per_diameter[k], b.loads.energy_per_diameter[k], 1e-14);
          }
        // Energy: force (~1e-3) times the 1e-16 round-off of Delta; 1e-17 is a margin of 100.
        EXPECT_NEAR(ea.elastic_bond_energy, eb.elastic_bond_energy, 1e-17) << "trial " << trial;
        EXPECT_NEAR(ea.damping_power, eb.damping_power, 1e-17) << "trial " << trial; // force x velocity round-off
      }
  }

  TEST(BondLaw, ForcesAreMinusTheGradientOfTheEnergy)
  {
    // Central differences of U against the applied forces, torques and
    // dU/dD on a randomly deformed bond (seed 17).
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), 17);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(rng.get()); };
    Sample sample = testing::two_disks(0.98);
    sample.particles.rotation = {0.3, -1.1};
    sample.bonds = Bonds{};
    sample.bonds.add(sample.particles, 0, 1);
    for (std::size_t k = 0; k < 2; ++k)
      {
        sample.particles.x[k] += uniform(-1e-2, 1e-2);
        sample.particles.y[k] += uniform(-1e-2, 1e-2);
        sample.particles.rotation[k] += uniform(-1e-2, 1e-2);
      }
    System s = testing::system_of(sample);
    const BondAction a = action_of(s, stiffness);
    const double h = 1e-6;
    const auto energy_after = [&](const std::function<void(System &)> &move) {
      System t = s;
      move(t);
      return action_of(t, stiffness).energy;
    };
    // Central differences: truncation h^2 U''' ~ 1e-12, round-off
    // 1e-16 U / h ~ 1e-14; 1e-9 absolute leaves a margin of 100.
    const double tolerance = 1e-9;
    const double dU_dxj = (energy_after([&](System &t) { t.particles.x[1] += h; }) -
                           energy_after([&](System &t) { t.particles.x[1] -= h; })) / (2 * h);
    const double dU_dyi = (energy_after([&](System &t) { t.particles.y[0] += h; }) -
                           energy_after([&](System &t) { t.particles.y[0] -= h; })) / (2 * h);
    const double dU_dthetaj = (energy_after([&](System &t) { t.particles.rotation[1] += h; }) -
                               energy_after([&](System &t) { t.particles.rotation[1] -= h; })) / (2 * h);
    const double dU_dthetai = (energy_after([&](System &t) { t.particles.rotation[0] += h; }) -
                               energy_after([&](System &t) { t.particles.rotation[0] -= h; })) / (2 * h);
    const double dU_dDi = (energy_after([&](System &t) { t.particles.diameter[0] += h; }) -
                           energy_after([&](System &t) { t.particles.diameter[0] -= h; })) / (2 * h);
    ASSERT_GT(std::fabs(a.force_x), 1e-4); // deformed enough to test something
    EXPECT_NEAR(a.force_x, -dU_dxj, tolerance);
    EXPECT_NEAR(-a.force_y, -dU_dyi, tolerance);
    EXPECT_NEAR(a.torque_j, -dU_dthetaj, tolerance);
    EXPECT_NEAR(a.torque_i, -dU_dthetai, tolerance);
    EXPECT_NEAR(a.energy_per_diameter_i, dU_dDi, tolerance);
  }

  // ---- rupture on the yield surface -----------------------------------

  namespace
  {
    struct Rupture
    {
      int step = -1;           ///< increment at which the bond broke
      BreakRecord record{};
      double zeta_before = 0;  ///< zeta at the last intact increment
    };

    /// Drives two bonded disks along `place(lambda)` for lambda = k h,
    /// evaluating statically after each increment, until the bond breaks.
    Rupture drive_to_rupture(const std::function<void(Particles &, double)> &place, const double h,
                             const ContactParameters &c, const int max_steps = 100000)
    {
      System s = testing::system_of(testing::two_disks());
      const ContactLaw law = make_contact_law(c);
      Rupture r;
      std::vector<BreakRecord> breaks;
      for (int k = 1; k <= max_steps; ++k)
        {
          place(s.particles, k * h);
          const ContactEvaluation e = evaluate_contacts(s, law, 0.0, 0.0, k, breaks);
          if (!breaks.empty())
            {
              r.step   = k;
              r.record = breaks.front();
              return r;
            }
          r.zeta_before = e.max_zeta;
        }
      return r;
    }

    ContactParameters yield_parameters()
    {
      ContactParameters c;
      c.normal_stiffness = 1.0;
      c.tangential_stiffness = 0.5;
      c.rotational_stiffness = 0.1;
      c.normal_yield_force = 1e-3;
      c.tangential_yield_force = 2e-3;
      c.yield_moment = 3e-4;
      return c;
    }
  } // namespace

  TEST(BondRupture, PureTensionBreaksAtTheNormalYieldForce)
  {
    const ContactParameters c = yield_parameters();
    // lambda: opening of the gap; f_n = -E_n lambda. Increments of 1/997 of
    // the opening at yield, so no increment lands on the surface.
    const double at_yield = c.normal_yield_force / c.normal_stiffness;
    const double h = at_yield / 997.0 * 1.0001;
    const Rupture r = drive_to_rupture([](Particles &p, double lambda) { p.x[1] = 1.0 + lambda; }, h, c);
    ASSERT_GT(r.step, 0);
    // It breaks at the first increment past the surface, not before.
    EXPECT_LT((r.step - 1) * h, at_yield);
    EXPECT_GE(r.step * h, at_yield);
    EXPECT_LT(r.zeta_before, 0.0);
    EXPECT_GE(r.record.zeta, 0.0);
    EXPECT_LE(r.record.zeta, c.normal_stiffness * h / c.normal_yield_force * 1.001); // within one increment
    EXPECT_NEAR(r.record.normal_force, -c.normal_yield_force, c.normal_stiffness * h);
    EXPECT_EQ(r.record.dominant, YieldTerm::normal);
  }

  TEST(BondRupture, CompressionAloneNeverBreaks)
  {
    const ContactParameters c = yield_parameters();
    // Compressed to 100 times the tensile strength.
    const Rupture r = drive_to_rupture([](Particles &p, double lambda) { p.x[1] = 1.0 - lambda; },
                                       0.1 * c.normal_yield_force, c, 1000);
    EXPECT_EQ(r.step, -1);
  }

  TEST(BondRupture, PureShearBreaksAtTheTangentialYieldForce)
  {
    const ContactParameters c = yield_parameters();
    // j on the circle x_j = 2R cos(psi) (cos psi, sin psi): Delta stays
    // perpendicular to n, so d_n = 0 and gamma = 0 exactly; |d_t| = sin psi.
    const double psi_at_yield = std::asin(c.tangential_yield_force / c.tangential_stiffness);
    const double h = psi_at_yield / 997.0 * 1.0001;
    const Rupture r = drive_to_rupture(
      [](Particles &p, double psi) {
        p.x[1] = std::cos(psi) * std::cos(psi);
        p.y[1] = std::cos(psi) * std::sin(psi);
      },
      h, c);
    ASSERT_GT(r.step, 0);
    EXPECT_LT((r.step - 1) * h, psi_at_yield);
    EXPECT_GE(r.step * h, psi_at_yield);
    EXPECT_NEAR(r.record.normal_force, 0.0, 1e-15);
    EXPECT_NEAR(std::fabs(r.record.tangential_force), c.tangential_yield_force,
                c.tangential_stiffness * h); // one increment
    EXPECT_EQ(r.record.dominant, YieldTerm::tangential);
  }

  TEST(BondRupture, PureBendingBreaksAtTheYieldMoment)
  {
    const ContactParameters c = yield_parameters();
    const double gamma_at_yield = c.yield_moment / c.rotational_stiffness;
    const double h = gamma_at_yield / 997.0 * 1.0001;
    const Rupture r = drive_to_rupture(
      [](Particles &p, double gamma) {
        p.rotation[0] = -0.5 * gamma;
        p.rotation[1] = 0.5 * gamma;
        p.x[1] = std::cos(0.5 * gamma);
      },
      h, c);
    ASSERT_GT(r.step, 0);
    EXPECT_LT((r.step - 1) * h, gamma_at_yield);
    EXPECT_GE(r.step * h, gamma_at_yield);
    EXPECT_NEAR(r.record.moment, c.yield_moment, c.rotational_stiffness * h);
    EXPECT_EQ(r.record.dominant, YieldTerm::rotational);
  }

  TEST(BondRupture, CombinedPathBreaksOnTheSurface)
  {
    // Tension, shear and bending together, along a straight path in the
    // positions: the bond breaks at the first increment with zeta >= 0,
    // whose zeta is within one increment's change of zeta of the surface.
    const ContactParameters c = yield_parameters();
    const double h = 1e-7;
    const auto place = [](Particles &p, double s) {
      p.x[1] = 1.0 + 0.4 * s;
      p.y[1] = 1.0 * s;
      p.rotation[1] = -1.0 * s; // edge point of j moves 1.5 s along y
    };
    const Rupture r = drive_to_rupture(place, h, c);
    ASSERT_GT(r.step, 0);
    EXPECT_LT(r.zeta_before, 0.0);
    EXPECT_GE(r.record.zeta, 0.0);
    EXPECT_LE(r.record.zeta, 1.5 * (r.record.zeta - r.zeta_before)); // within ~one increment
    EXPECT_LT(r.record.zeta - r.zeta_before, 1e-3); // increments are fine
    // All three terms contribute.
    EXPECT_LT(r.record.normal_force, -0.05 * c.normal_yield_force);
    EXPECT_GT(std::fabs(r.record.tangential_force), 0.05 * c.tangential_yield_force);
    EXPECT_GT(std::fabs(r.record.moment), 0.05 * c.yield_moment);
    EXPECT_NEAR(yield_function(r.record.normal_force, r.record.tangential_force, r.record.moment,
                               {c.normal_yield_force, c.tangential_yield_force, c.yield_moment}),
                r.record.zeta, 1e-12);
  }

  TEST(YieldSurface, ValuesAtTheThreeCornersAndSignConvention)
  {
    const YieldStrength y{2.0, 3.0, 5.0};
    EXPECT_DOUBLE_EQ(yield_function(-2.0, 0.0, 0.0, y), 0.0); // tension at f_n^y
    EXPECT_DOUBLE_EQ(yield_function(0.0, 3.0, 0.0, y), 0.0);
    EXPECT_DOUBLE_EQ(yield_function(0.0, -3.0, 0.0, y), 0.0);
    EXPECT_DOUBLE_EQ(yield_function(0.0, 0.0, -5.0, y), 0.0);
    EXPECT_DOUBLE_EQ(yield_function(0.0, 0.0, 0.0, y), -1.0);
    EXPECT_LT(yield_function(1e6, 0.0, 0.0, y), 0.0);          // compression never breaks
    EXPECT_LT(yield_function(2.0, 3.0, 0.0, y), 0.0);          // compression strengthens shear
    EXPECT_EQ(dominant_yield_term(-2.0, 0.1, 0.1, y), YieldTerm::normal);
    EXPECT_EQ(dominant_yield_term(-0.1, 3.0, 0.1, y), YieldTerm::tangential);
    EXPECT_EQ(dominant_yield_term(0.5, 0.1, 5.0, y), YieldTerm::rotational);
  }
} // namespace swellcheck::dem

namespace swellcheck::dem
{
  TEST(BondLoop, EveryBondGetsTheSameNumbersInAnyLaneOfFourOrAlone)
  {
    // The bond loop evaluates four bonds at a time (their particles' records
    // transposed into lanes, their loads transposed back) and the rest one
    // at a time. A bond's numbers must not depend on where it falls: the
    // same network with its bonds in rotated orders puts each bond in every
    // lane and in the one-at-a-time rest, and each bond's loads, zeta and
    // tension must agree bit for bit. A bond far beyond yield (rupture: a
    // factor 0 in its lanes only) and rotations outside the series' range
    // (the library's sincos) are among them. Its zeta must also be the
    // scalar law's (evaluate_bond), to round-off.
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), 29);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(rng.get()); };
    const Sample sample = testing::lattice(19, 1.2, 3);
    const std::size_t bonds = sample.bonds.size();
    ASSERT_GE(bonds, 9u);
    ASSERT_NE(bonds % 4, 0u) << "the lattice should leave a rest of one-at-a-time bonds";
    Particles moved = sample.particles;
    for (std::size_t k = 0; k < moved.size(); ++k)
      {
        moved.x[k] += uniform(-1e-4, 1e-4);
        moved.y[k] += uniform(-1e-4, 1e-4);
        moved.rotation[k] = k % 5 == 0 ? uniform(0.015, 0.02) : uniform(-5e-3, 5e-3);
        moved.diameter[k] *= 1.0 + uniform(-1e-3, 1e-3);
      }
    std::vector<double> vx(moved.size()), vy(moved.size()), omega(moved.size()), rate(moved.size());
    for (std::size_t k = 0; k < moved.size(); ++k)
      {
        vx[k] = uniform(-1e-2, 1e-2);
        vy[k] = uniform(-1e-2, 1e-2);
        omega[k] = uniform(-1e-2, 1e-2);
        rate[k] = uniform(-1e-3, 1e-3);
      }
    moved.x[sample.bonds.j[0]] += 0.05; // bond 0 (and a neighbour or two) far beyond yield in tension

    ContactParameters c;
    c.damping_ratio = 0.1;
    // Strengths that the rotations outside the series' range (edge points
    // turned by up to 0.01, moments up to 2e-3) stay within.
    c.normal_yield_force = 1e-2;
    c.tangential_yield_force = 1e-1;
    c.yield_moment = 1e-2;
    const ContactLaw law = make_contact_law(c);
    const YieldSurface surface(law.strength);

    struct Outcome
    {
      std::vector<EndLoad> on_i, on_j;
      std::vector<double> zeta, tension;
    };
    // Evaluates the network with its bonds in order[m] = original bond index.
    const auto evaluate = [&](const std::vector<std::size_t> &order) {
      System s;
      s.particles = moved;
      for (const std::size_t k : order)
        s.bonds.add(sample.bonds.i[k], sample.bonds.j[k], sample.bonds.arm_i_x[k], sample.bonds.arm_i_y[k],
                    sample.bonds.arm_j_x[k], sample.bonds.arm_j_y[k], sample.bonds.rotation_reference[k]);
      s.resize_work_arrays();
      s.vx_predicted = vx;
      s.vy_predicted = vy;
      s.omega_predicted = omega;
      s.swelling_rate = rate;
      std::vector<BreakRecord> breaks;
      evaluate_contacts(s, law, 0.0, 0.0, 0, breaks);
      EXPECT_GE(breaks.size(), 1u);
      EXPECT_LE(breaks.size(), 4u);
      Outcome o{std::vector<EndLoad>(bonds), std::vector<EndLoad>(bonds), std::vector<double>(bonds),
                std::vector<double>(bonds)};
      for (std::size_t m = 0; m < bonds; ++m)
        {
          o.on_i[order[m]] = s.bond_loads.end[2 * m];
          o.on_j[order[m]] = s.bond_loads.end[2 * m + 1];
          o.zeta[order[m]] = s.bond_loads.zeta[m];
          o.tension[order[m]] = s.bond_loads.tension[m];
        }
      return o;
    };
    std::vector<std::size_t> order(bonds);
    for (std::size_t m = 0; m < bonds; ++m)
      order[m] = m;
    const Outcome reference = evaluate(order);

    // The scalar law's zeta, bond by bond.
    for (std::size_t k = 0; k < bonds; ++k)
      {
        const auto end = [&](const std::uint32_t p, const double arm_x, const double arm_y) {
          double sine, cosine;
          sincos_of_small(moved.rotation[p], sine, cosine);
          return BondEnd{moved.x[p], moved.y[p], cosine, sine, moved.rotation[p], 0.5 * moved.diameter[p], arm_x, arm_y};
        };
        const BondAction a =
          evaluate_bond(end(sample.bonds.i[k], sample.bonds.arm_i_x[k], sample.bonds.arm_i_y[k]),
                        end(sample.bonds.j[k], sample.bonds.arm_j_x[k], sample.bonds.arm_j_y[k]),
                        sample.bonds.rotation_reference[k], law.stiffness);
        // This file is not built for the CPU (no FMA contraction), the
        // bond loop is: they agree to round-off, |zeta| ~ 1, 1e-14 is 50 ulp.
        EXPECT_NEAR(reference.zeta[k], bond_yield_function(a, surface), 1e-14) << "bond " << k;
      }
    EXPECT_GT(reference.zeta[0], 0.0);
    for (std::size_t k = 0; k < bonds; ++k)
      if (reference.zeta[k] >= 0.0) // broken: it exerts nothing
        {
          EXPECT_EQ(reference.on_j[k].fx, 0.0) << "bond " << k;
          EXPECT_EQ(reference.on_i[k].torque, 0.0) << "bond " << k;
          EXPECT_EQ(reference.tension[k], 0.0) << "bond " << k;
        }
      else // every other bond acts
        {
          EXPECT_NE(reference.on_j[k].fx, 0.0) << "bond " << k;
          EXPECT_NE(reference.on_i[k].torque, 0.0) << "bond " << k;
        }

    for (std::size_t shift = 1; shift <= 7; ++shift)
      {
        for (std::size_t m = 0; m < bonds; ++m)
          order[m] = (m + shift) % bonds;
        if (shift == 7)
          std::reverse(order.begin(), order.end());
        const Outcome o = evaluate(order);
        for (std::size_t k = 0; k < bonds; ++k)
          {
            const auto same = [](const EndLoad &a, const EndLoad &b) {
              return a.fx == b.fx && a.fy == b.fy && a.torque == b.torque &&
                     a.energy_per_diameter == b.energy_per_diameter;
            };
            EXPECT_TRUE(same(o.on_i[k], reference.on_i[k])) << "bond " << k << ", order shifted by " << shift;
            EXPECT_TRUE(same(o.on_j[k], reference.on_j[k])) << "bond " << k << ", order shifted by " << shift;
            EXPECT_EQ(o.zeta[k], reference.zeta[k]) << "bond " << k << ", order shifted by " << shift;
            EXPECT_EQ(o.tension[k], reference.tension[k]) << "bond " << k << ", order shifted by " << shift;
          }
      }
  }
} // namespace swellcheck::dem
