// The one-parameter fit of the effective modulus E: a continuum stress
// profile is linear in E (sigma = E g(r, t) for the paper's Eq. 8 and for the
// exact solution of the rate equations alike), so E is a weighted linear
// least-squares slope of the DEM stresses against the model at E = 1.
//
// The interval. Neighbouring annuli share contacts and force chains, so the
// residuals of one profile are correlated and the textbook interval from the
// residuals is too narrow. The sample is instead cut into angular sectors,
// each giving its own profiles and its own fit: the sector estimates are an
// ensemble of nearly independent replicas (the correlation length of the
// forces, a few diameters, is smaller than a sector), and their spread gives
// a Student-t interval with sectors - 1 degrees of freedom.
#pragma once

#include <cstddef>
#include <vector>

namespace swellcheck::compare
{
  /// One DEM measurement and the model at the same point, at E = 1.
  struct ProfilePoint
  {
    double       time     = 0.0;
    double       r_over_R = 0.0;
    unsigned int sector   = 0;
    double       sigma_rr = 0.0, sigma_tt = 0.0; ///< DEM, in one sector
    double       model_rr = 0.0, model_tt = 0.0; ///< continuum at E = 1
  };

  struct ModulusFit
  {
    double      E              = 0.0; ///< mean of the sector estimates
    double      ci95_low       = 0.0;
    double      ci95_high      = 0.0;
    double      standard_error = 0.0;
    std::vector<double> sector_estimates;
    double      pooled_E       = 0.0; ///< one fit through every point
    double      naive_ci95_low = 0.0, naive_ci95_high = 0.0; ///< from the residuals, ignoring correlation
    double      relative_rms_residual = 0.0; ///< rms(sigma - E g) / rms(E g), pooled
    std::size_t points = 0;
  };

  /// Fits E to sigma_rr and sigma_tt together. Needs at least two sectors
  /// with data; throws std::invalid_argument otherwise.
  ModulusFit fit_modulus(const std::vector<ProfilePoint> &points, unsigned int sectors);
} // namespace swellcheck::compare
