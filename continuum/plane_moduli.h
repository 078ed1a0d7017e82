// The two plane idealisations of the disk reduced to one in-plane Hooke law.
#pragma once

#include "continuum/parameters.h"

namespace swellcheck::continuum
{
  /// In-plane isotropic Hooke law sigma = -C [(1 - nu_p) tr(e) I + ... ] in
  /// the form used throughout continuum/ (compression positive):
  ///   sigma_rr = -stiffness * (e_rr + poisson * e_tt),
  ///   sigma_tt = -stiffness * (e_tt + poisson * e_rr),
  /// with e the elastic strain, stiffness = modulus / (1 - poisson^2).
  /// Plane stress (sigma_zz = 0): modulus = E, poisson = nu.
  /// Plane strain (total eps_zz = 0, metric change in-plane only, as the
  /// paper's 2D model): modulus = E / (1 - nu^2), poisson = nu / (1 - nu);
  /// then stiffness = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = lambda + 2 mu.
  struct PlaneModuli
  {
    double modulus;   ///< E' of the in-plane law
    double poisson;   ///< nu' of the in-plane law
    double stiffness; ///< E' / (1 - nu'^2)
  };

  PlaneModuli plane_moduli(const Parameters &parameters);
} // namespace swellcheck::continuum
