// The paper's reported numbers against this run: the reproduction table.
// Apart from the verification checks (compare/check_table.h), which decide
// the exit status: a claim is "reproduced" when the paper's value lies inside
// the run's own uncertainty interval, never inside a wide tolerance, and the
// reason says what is known about the difference.
#pragma once

#include "compare/contact_network.h"
#include "compare/failure_analysis.h"

#include <string>
#include <utility>
#include <vector>

namespace swellcheck::compare
{
  struct Claim
  {
    std::string claim;  ///< what the paper states, e.g. "sigma_th / sigma_y"
    double      paper = 0.0;
    double      value = 0.0;
    double      low = 0.0, high = 0.0; ///< the run's own interval
    std::string interval_from;         ///< how the interval was obtained
    bool        reproduced = false;    ///< low <= paper <= high
    std::string reason;                ///< what is known about the difference
  };

  /// A claim, decided: reproduced only if the interval is finite and holds
  /// the paper's value.
  Claim make_claim(const std::string &claim, double paper, double value, double low, double high,
                   const std::string &interval_from, const std::string &reason);

  /// Value +- the 95% Student-t half-width of the mean of `values` (their
  /// scatter: per-sector values, the bonds of a failure zone, the seeds of
  /// an ensemble): [value - h, value + h]; NaN for fewer than two values.
  std::pair<double, double> mean_interval(double value, const std::vector<double> &values);

  /// Solid fraction and coordination (2 bonds / disks) of each of `sectors`
  /// equal sectors of the disk r <= radius about `centre`: disks by their
  /// centre, bonds by their contact point.
  struct SectorStatistics
  {
    std::vector<double> solid_fraction, coordination;
  };
  SectorStatistics sample_statistics_by_sector(const std::vector<Disk> &disks,
                                               const std::vector<ContactForce> &contacts,
                                               const Point &centre, double radius, unsigned sectors);

  struct ReproductionInput
  {
    double           solid_fraction = 0.0, coordination = 0.0; ///< the sample's (sample.json)
    SectorStatistics sectors;                                   ///< of the sample at t = 0
    bool             failed = false;                            ///< a bond broke
    std::string      not_reached; ///< why there is no failure to compare, if !failed
    Strength         strength;
    double           E = 0.0, E_low = 0.0, E_high = 0.0; ///< the fit of E and its 95% interval
    FailureZone      failure_zone; ///< about the first break, before it
    /// (t, strongest / mean tensile force of the whole sample) of the DEM's
    /// series rows before the first break.
    std::vector<std::pair<double, double>> force_ratio_history;
    double                                 first_break = 0.0;
  };

  /// Solid fraction 0.89, coordination 3.8, sigma_th / sigma_y 4.3 and the
  /// force ratio 5 of the paper (the failure zone's) against the run.
  std::vector<Claim> reproduction_table(const ReproductionInput &in);
} // namespace swellcheck::compare
