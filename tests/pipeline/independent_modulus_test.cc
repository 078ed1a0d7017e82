// The independent elastic test (pipeline/sample_moduli.h, the production
// code) recovers the closed-form moduli of a bonded triangular lattice of
// central springs, and its linear network solve agrees with a dynamic
// relaxation on a prepared sample.
#include "pipeline/sample_moduli.h"

#include "rundir/errors.h"

#include "dem/lattice_sample.h"
#include "dem/sample_preparation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace swellcheck::pipeline
{
  TEST(IndependentModulus, BondedTriangularLatticeGivesItsClosedFormModuli)
  {
    // Central springs only (E_t = E_gamma = 0) on a triangular lattice of
    // touching unit disks: E_2D = 2 E_n / sqrt(3), nu = 1/3.
    dem::SampleParameters sample;
    sample.particles = 1000;
    const dem::Sample lattice = dem::make_bonded_triangular_lattice(sample);
    dem::ContactParameters contact;
    contact.tangential_stiffness = 0.0;
    contact.rotational_stiffness = 0.0;
    const double e = 1e-4;
    for (const std::optional<double> relaxation : {std::optional<double>(), std::optional<double>(1e-6)})
      {
        SCOPED_TRACE(relaxation ? "dynamic relaxation" : "linear network solve");
        const auto m = measure_sample_moduli(lattice, contact, e, relaxation).moduli;
        // A perfect lattice deforms affinely: what is left is the
        // discreteness of the control disk (coarse_grained_stress_test.cc:
        // ~1e-3 at widths of 10 spacings; measured here 2.7e-3 on E) and
        // the relaxation's residual (1e-6 of the mean force); 2e-2 covers
        // both with margin.
        EXPECT_NEAR(m.youngs, 2.0 / std::sqrt(3.0), 2e-2 * m.youngs);
        EXPECT_NEAR(m.poisson, 1.0 / 3.0, 2e-2);
      }
  }

  TEST(IndependentModulus, LinearSolveAgreesWithTheDynamicRelaxationOfAPreparedSample)
  {
    dem::SampleParameters sample;
    sample.particles = 200;
    const dem::Sample            prepared = dem::SamplePreparation(sample, {}).run().sample;
    const dem::ContactParameters contact;
    const double                 e       = 1e-4;
    const auto linear  = measure_sample_moduli(prepared, contact, e).moduli;
    const auto dynamic = measure_sample_moduli(prepared, contact, e, 1e-5).moduli;
    // The dynamic run stops at an unbalanced force of 1e-5 of the mean
    // contact force, and its bond law carries the geometric term that the
    // linearisation drops (second order in the strain 1e-4): agreement to
    // 1e-3 is what both allow (measured: 1e-5).
    EXPECT_NEAR(linear.youngs, dynamic.youngs, 1e-3 * dynamic.youngs);
    EXPECT_NEAR(linear.poisson, dynamic.poisson, 1e-3);
    EXPECT_GT(linear.youngs, 0.0);
  }

  TEST(IndependentModulus, ASampleWithoutRoomForTheTestIsRefusedBeforeItsSolve)
  {
    // The held ring (2.5 D_min), the margin (2) and a control disk (1): a
    // lattice of radius below 5.5 D_min has no room; the check before the
    // solve and the solve itself refuse it alike, naming Sample/particles.
    dem::SampleParameters small;
    small.particles = 60;
    const dem::Sample lattice = dem::make_bonded_triangular_lattice(small);
    ASSERT_LT(lattice.initial_radius, 5.5);
    const auto refusal = [](const std::function<void()> &run) {
      try
        {
          run();
        }
      catch (const rundir::InputError &error)
        {
          return std::string(error.what());
        }
      return std::string();
    };
    for (const auto &message : {refusal([&] { require_room_for_elastic_test(lattice); }),
                                refusal([&] { measure_sample_moduli(lattice, {}, 1e-4); })})
      {
        EXPECT_NE(message.find("too small for the elastic test"), std::string::npos) << message;
        EXPECT_NE(message.find("Sample/particles"), std::string::npos) << message;
      }
    dem::SampleParameters large;
    large.particles = 400;
    EXPECT_NO_THROW(require_room_for_elastic_test(dem::make_bonded_triangular_lattice(large)));
  }
} // namespace swellcheck::pipeline
