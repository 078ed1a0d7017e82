// Failure: where and when the first bond breaks, the failure zone, and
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
    Point       position; ///< the broken bond's contact point
  };

  /// The first break. Throws std::invalid_argument if there is none.
  CrackInitiation crack_initiation(const std::vector<BreakEvent> &breaks);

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
    /// The paper's "strongest tensile force ... by a factor 5 [above] the
    /// mean tensile force", set against its 5: the strongest tensile force of
    /// the sample over the mean tensile force of the failure zone, in the
    /// last snapshot before the first break. sigma_th / sigma_y compares
    /// f_n^y with the mean force where the sample fails, so this is the
    /// ratio its argument needs.
    double force_ratio = 0.0;
    /// The same strongest force over the whole sample's mean tensile force
    /// just before the first break (dem/series.csv): reported beside it, it
    /// mostly measures the radial gradient of the mean tension.
    double force_ratio_sample = 0.0;
  };

  /// The strongest and the mean tensile normal force (-f_n) of the intact
  /// bonds, as the DEM measures them over the whole sample (dem/series.csv
  /// max_tensile_force, mean_tensile_force): their one producer.
  struct TensileForces
  {
    double strongest = 0.0, mean = 0.0;
  };

  /// The failure zone: the intact bonds with their contact point within
  /// `radius` of the first break, in the last snapshot before it.
  struct FailureZone
  {
    Point               centre;
    double              radius = 0.0;
    std::vector<double> tensile_forces; ///< -f_n > 0 of the zone's intact bonds in tension
    double              strongest = 0.0; ///< the largest -f_n over every intact bond of the snapshot
    double              mean() const;    ///< of tensile_forces; NaN if there are none
  };
  FailureZone failure_zone(const std::vector<ContactForce> &contacts, const Point &centre, double radius);

  /// The first break's time: infinity if no bond broke.
  double first_break_time(const std::vector<BreakEvent> &breaks);

  /// The theoretical strength of the paper's Eq. 10 from the statistics of
  /// the control volume, set against a measured sigma_y, and the force
  /// ratios of the failure zone and of the sample's series just before the
  /// first break.
  Strength tensile_strength(double sigma_y, const ContactStatistics &statistics,
                            double normal_yield_force, const FailureZone &zone,
                            const TensileForces &sample_at_failure);

  /// A straight line y = intercept + slope t by least squares (GSL), with
  /// the coefficient of determination.
  struct LinearFit
  {
    double slope = 0.0, intercept = 0.0, slope_standard_error = 0.0, r_squared = 0.0;
  };
  LinearFit fit_line(const std::vector<double> &t, const std::vector<double> &y);
} // namespace swellcheck::compare
