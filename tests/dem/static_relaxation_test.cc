// Static relaxation with the background drag (dem/static_relaxation.h): the
// drag leaves the equilibrium where it is, and with it the preparation's
// relaxation grows with the sample's radius, not its area.
#include "dem/sample_preparation.h"
#include "dem/static_relaxation.h"

#include "test_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    StrainedLattice plain = strained_lattice(300, 0.0), dragged = strained_lattice(300, drag_of(300));
    const ContactParameters contact;
    const ContactLaw        law = make_contact_law(contact);
    const RelaxationOutcome a = relax_to_equilibrium(plain.system, law, contact, plain.settings, "plain");
    const RelaxationOutcome b =
      relax_to_equilibrium(dragged.system, law, contact, dragged.settings, "dragged");
    EXPECT_LT(a.unbalanced_ratio, 1e-9);
    EXPECT_LT(b.unbalanced_ratio, 1e-9);
    // Both stop within 1e-9 of the mean force of one equilibrium; the strain
    // moved the disks by up to 1e-3 (measured: 1.1e-12 apart).
    double largest = 0.0;
    for (std::size_t k = 0; k < plain.system.particles.size(); ++k)
      largest = std::max(largest, std::hypot(plain.system.particles.x[k] - dragged.system.particles.x[k],
                                             plain.system.particles.y[k] - dragged.system.particles.y[k]));
    EXPECT_LT(largest, 1e-9);
    // And the drag got there in fewer steps (measured 3350 against 50950).
    EXPECT_LT(b.steps, a.steps);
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
