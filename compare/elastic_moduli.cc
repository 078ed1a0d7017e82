#include "compare/elastic_moduli.h"

#include <cmath>

#include <stdexcept>

namespace swellcheck::compare
{
  ElasticModuli moduli_from_strain_tests(const Tensor2 &isotropic, const Tensor2 &shear,
                                         const double strain)
  {
    if (strain == 0.0)
      throw std::invalid_argument("moduli_from_strain_tests: the strain must not be zero");
    ElasticModuli m;
    // sigma = -(2 K e) I under e I; sigma_xx - sigma_yy = -4 mu e under diag(e, -e).
    m.bulk    = -(isotropic.xx + isotropic.yy) / (4.0 * strain);
    m.shear   = -(shear.xx - shear.yy) / (4.0 * strain);
    m.youngs  = 4.0 * m.bulk * m.shear / (m.bulk + m.shear);
    m.poisson = (m.bulk - m.shear) / (m.bulk + m.shear);
    return m;
  }

  double wave_speed(const double youngs_modulus, const double areal_density)
  {
    return std::sqrt(youngs_modulus / areal_density);
  }
} // namespace swellcheck::compare
