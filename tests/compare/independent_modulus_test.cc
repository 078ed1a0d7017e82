// The independent elastic test recovers the closed-form moduli of a bonded
// triangular lattice of central springs, through the coarse-grained stress.
#include "compare/coarse_grained_stress.h"
#include "compare/elastic_moduli.h"

#include "dem/elastic_test.h"
#include "dem/lattice_sample.h"
#include "dem/sample_preparation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swellcheck::compare
{
  namespace
  {
    Tensor2 interior_stress(const dem::ElasticTestOutcome &outcome, const double R0)
    {
      std::vector<ContactForce> contacts;
      for (const auto &c : outcome.relaxation.contacts)
        {
          ContactForce f;
          f.position = {c.contact_x, c.contact_y};
          f.start    = {c.contact_x - 0.5 * c.branch_x, c.contact_y - 0.5 * c.branch_y};
          f.lx = c.branch_x, f.ly = c.branch_y;
          f.fx = c.force_x, f.fy = c.force_y;
          contacts.push_back(f);
        }
      AnnulusGrid grid;
      // A disk well inside the free particles: the held ring and its
      // neighbours are left out.
      grid.inner_radius = outcome.interior_radius - 2.0;
      grid.width        = 1.0;
      grid.outer_radius = R0 + 1.0;
      return annulus_stress_profile(contacts, grid).front().cartesian;
    }
  } // namespace

  TEST(ElasticModuli, RecoverLameModuliFromTheirStresses)
  {
    const double lambda = 0.7, mu = 0.4, e = 1e-4;
    const Tensor2 iso{-2 * (lambda + mu) * e, 0.0, 0.0, -2 * (lambda + mu) * e};
    const Tensor2 shear{-2 * mu * e, 0.0, 0.0, 2 * mu * e};
    const auto m = moduli_from_strain_tests(iso, shear, e);
    EXPECT_NEAR(m.bulk, lambda + mu, 1e-12);
    EXPECT_NEAR(m.shear, mu, 1e-12);
    EXPECT_NEAR(m.youngs, 4 * mu * (lambda + mu) / (lambda + 2 * mu), 1e-12);
    EXPECT_NEAR(m.poisson, lambda / (lambda + 2 * mu), 1e-12);
  }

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
    const double e = 1e-4, boundary = 2.5;
    for (const bool linear : {false, true})
      {
        SCOPED_TRACE(linear ? "linear network solve" : "dynamic relaxation");
        const auto test = [&](const dem::HomogeneousStrain &strain) {
          return linear ? dem::linear_strained_equilibrium(lattice, contact, strain, boundary)
                        : dem::strained_equilibrium(lattice, contact, strain, boundary, 1e-6);
        };
        const auto m = moduli_from_strain_tests(
          interior_stress(test({e, 0.0, e}), lattice.initial_radius),
          interior_stress(test({e, 0.0, -e}), lattice.initial_radius), e);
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
    const double                 e = 1e-4, boundary = 2.5;
    const auto moduli = [&](const bool linear) {
      const auto test = [&](const dem::HomogeneousStrain &strain) {
        return linear ? dem::linear_strained_equilibrium(prepared, contact, strain, boundary)
                      : dem::strained_equilibrium(prepared, contact, strain, boundary, 1e-5);
      };
      return moduli_from_strain_tests(interior_stress(test({e, 0.0, e}), prepared.initial_radius),
                                      interior_stress(test({e, 0.0, -e}), prepared.initial_radius),
                                      e);
    };
    const auto linear = moduli(true), dynamic = moduli(false);
    // The dynamic run stops at an unbalanced force of 1e-5 of the mean
    // contact force, and its bond law carries the geometric term that the
    // linearisation drops (second order in the strain 1e-4): agreement to
    // 1e-3 is what both allow (measured: 1e-5).
    EXPECT_NEAR(linear.youngs, dynamic.youngs, 1e-3 * dynamic.youngs);
    EXPECT_NEAR(linear.poisson, dynamic.poisson, 1e-3);
    EXPECT_GT(linear.youngs, 0.0);
  }
} // namespace swellcheck::compare
