// 2D elastic moduli from two homogeneous strain tests (dem/elastic_test.h):
// an isotropic strain e I gives the bulk modulus, a pure shear
// diag(e, -e) the shear modulus; compression positive, so sigma = -C : eps.
#pragma once

#include "compare/contact_network.h"

namespace swellcheck::compare
{
  struct ElasticModuli
  {
    double bulk    = 0.0; ///< K = lambda + mu (2D)
    double shear   = 0.0; ///< mu
    double youngs  = 0.0; ///< E = 4 K mu / (K + mu)
    double poisson = 0.0; ///< nu = (K - mu) / (K + mu)
  };

  /// The elastic wave speed c = sqrt(E / rho) of a 2D medium of modulus E and
  /// areal density rho (the disks' density times the solid fraction): the
  /// scale of the dynamic lag of a loading (R0 / c is the transit time).
  double wave_speed(double youngs_modulus, double areal_density);

  /// Moduli from the stress under the isotropic strain `strain` I and under
  /// the pure shear diag(strain, -strain).
  ElasticModuli moduli_from_strain_tests(const Tensor2 &isotropic_stress,
                                         const Tensor2 &shear_stress, double strain);
} // namespace swellcheck::compare
