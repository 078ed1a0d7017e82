// Failure: where and when the first bond breaks, how the crack runs, and
// the tensile strength against the theoretical n_c <l> f_n^y.
#pragma once

#include "compare/contact_network.h"

#include <string>
#include <vector>

namespace swellcheck::compare
{
  struct CrackInitiation
  {
    double      time     = 0.0;
    double      r_over_R = 0.0;
    std::string place; ///< "center" (r/R < 1/2) or "edge"
  };

  /// The first break. Throws std::invalid_argument if there is none.
  CrackInitiation crack_initiation(const std::vector<BreakEvent> &breaks);

  /// The crack front after each break: the farthest r/R reached so far
  /// outward (swelling: cracks start at the centre) or inward (shrinkage).
  struct CrackFrontPoint
  {
    double      time     = 0.0;
    double      r_over_R = 0.0;
    std::size_t breaks   = 0;
  };
  std::vector<CrackFrontPoint> crack_front(const std::vector<BreakEvent> &breaks, bool outward);

  /// Bonded-contact statistics in a control volume: the disk r <= radius
  /// about `centre` (or the annulus inner < r <= outer).
  struct ContactStatistics
  {
    double      area                    = 0.0;
    std::size_t contacts                = 0; ///< bonded contacts with their contact point inside
    double      contacts_per_area       = 0.0; ///< n_c
    double      mean_branch_length      = 0.0; ///< <l>
  };
  ContactStatistics contact_statistics(const std::vector<ContactForce> &contacts,
                                       const Point &centre, double inner, double outer);

  struct Strength
  {
    double sigma_y     = 0.0; ///< measured tensile strength: the largest tensile stress at failure
    double sigma_th    = 0.0; ///< n_c <l> f_n^y
    double ratio       = 0.0; ///< sigma_th / sigma_y (paper: about 4.3)
    double force_ratio = 0.0; ///< strongest / mean tensile force before the first break (paper: about 5)
  };

  /// The strongest and the mean tensile normal force (-f_n) of the intact
  /// bonds, as the DEM measures them over the whole sample (dem/series.csv
  /// max_tensile_force, mean_tensile_force): their one producer.
  struct TensileForces
  {
    double strongest = 0.0, mean = 0.0;
  };

  /// The first break's time: infinity if no bond broke.
  double first_break_time(const std::vector<BreakEvent> &breaks);

  /// The theoretical strength of the paper's Eq. 10 from the statistics of
  /// the control volume, set against a measured sigma_y, and the force ratio
  /// of the DEM's tensile forces just before the first break.
  Strength tensile_strength(double sigma_y, const ContactStatistics &statistics,
                            double normal_yield_force, const TensileForces &at_failure);

  /// A straight line y = intercept + slope t by least squares (GSL), with
  /// the coefficient of determination.
  struct LinearFit
  {
    double slope = 0.0, intercept = 0.0, slope_standard_error = 0.0, r_squared = 0.0;
  };
  LinearFit fit_line(const std::vector<double> &t, const std::vector<double> &y);
} // namespace swellcheck::compare
