// The coarse-grained (Love-Weber) stress sigma_ij = (1/V) sum_c f_i l_j,
// globally and over concentric annuli in polar components (the paper's
// Eq. 3). Written once, here.
#pragma once

#include "compare/contact_network.h"

#include <vector>

namespace swellcheck::compare
{
  /// sum over contacts of f (x) l, for one contact (the stress formula's
  /// summand, in Cartesian axes).
  Tensor2 contact_moment(const ContactForce &contact);

  /// Rotates a Cartesian tensor into the polar axes (e_r, e_theta) at a
  /// point seen from `centre`: components (rr, rt; tr, tt) in (xx, xy; yx, yy).
  Tensor2 to_polar(const Tensor2 &cartesian, const Point &at, const Point &centre);

  /// The global Love-Weber stress of all contacts over an area V.
  Tensor2 love_weber_stress(const std::vector<ContactForce> &contacts, double area);

  /// Radial bins: a central disk of radius `inner_radius`, then annuli of
  /// width `width` out to `outer_radius` (a last annulus narrower than half a
  /// width is merged with the one inside it).
  struct AnnulusGrid
  {
    Point  centre;
    double inner_radius = 3.0;
    double width        = 2.0;
    double outer_radius = 20.0;

    std::vector<double> edges() const;
  };

  /// The stress in one annulus, with its uncertainty.
  struct AnnulusStress
  {
    double  r_inner = 0.0, r_outer = 0.0;
    double  r_mean = 0.0; ///< area-weighted mean radius, the abscissa of the profile
    double  area   = 0.0;
    Tensor2 cartesian;    ///< (1/A) sum w_c f (x) l, Cartesian axes
    Tensor2 polar;        ///< (1/A) sum w_c R_c^T (f (x) l) R_c, rotated at each contact
    double  weight = 0.0; ///< sum of the contacts' length shares in this annulus
    /// The same polar stress in each angular sector (area A / sectors each):
    /// the ensemble behind the uncertainties and the fits.
    std::vector<Tensor2> sector_polar;
    /// Standard errors of sigma_rr, sigma_tt, sigma_rt from the sector spread.
    double error_rr = 0.0, error_tt = 0.0, error_rt = 0.0;
  };

  /// Coarse-grained stress profile over the annuli of `grid`. A branch
  /// vector that crosses annuli is shared between them by length (the exact
  /// length of the segment between the two centres inside each annulus);
  /// parts beyond the outer edge count in the outermost annulus, so that the
  /// area-weighted annulus stresses sum exactly to the global Love-Weber
  /// stress over the disk of radius `grid.outer_radius`. Each contact's
  /// contribution is rotated into polar axes at its contact point.
  /// `sectors` (>= 2) angular sectors give the uncertainty.
  std::vector<AnnulusStress> annulus_stress_profile(const std::vector<ContactForce> &contacts,
                                                    const AnnulusGrid               &grid,
                                                    unsigned int                     sectors = 8);
} // namespace swellcheck::compare
