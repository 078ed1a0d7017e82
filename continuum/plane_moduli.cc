#include "continuum/plane_moduli.h"

namespace swellcheck::continuum
{
  PlaneModuli plane_moduli(const Parameters &parameters)
  {
    const double E  = parameters.youngs_modulus;
    const double nu = parameters.poisson_ratio;
    PlaneModuli  moduli{E, nu, 0.0};
    if (parameters.plane == PlaneModel::plane_strain)
      moduli = PlaneModuli{E / (1.0 - nu * nu), nu / (1.0 - nu), 0.0};
    moduli.stiffness = moduli.modulus / (1.0 - moduli.poisson * moduli.poisson);
    return moduli;
  }
} // namespace swellcheck::continuum
