// The 2D moduli from the stresses of an isotropic and a pure-shear strain.
#include "compare/elastic_moduli.h"

#include <gtest/gtest.h>

namespace swellcheck::compare
{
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
} // namespace swellcheck::compare
