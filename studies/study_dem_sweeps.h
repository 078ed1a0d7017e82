// The DEM sweeps of the studies: the time step, the swelling rate and the
// sample size, each point a study member (study_runs.h) whose fitted E and
// R(t) are set against the continuum (and, for the time step, against the
// finest step). Used by `study work-precision` (error against cost) and
// `study stability` (the swelling rate against the elastic wave transit
// time).
#pragma once

#include "studies/study_runs.h"

#include <cmath>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace swellcheck::studies
{
  struct SweepPoint
  {
    std::string sweep;     ///< "time step", "swelling rate", "sample size"
    double      value = 0; ///< the swept parameter
    unsigned    particles = 0;
    StudyMember member;
    double      E_error = NAN, R_error = NAN; ///< modulus_error, radius_error_over_strain (NaN if it stopped)
    /// Against the sweep's reference (time step: the finest step): |E/E_ref - 1| and the largest
    /// difference of the deviation R_dem/R0 - R_pred/R0 over the predicted strain.
    double E_self_error = NAN, R_self_error = NAN;
    /// R0 / c: the sample's elastic wave transit time, c = sqrt(E / rho_2D)
    /// with the sample's own E and its areal density.
    double transit_time = NAN;
    /// |alpha| R0 / c: the swelling over one transit time, the measure of
    /// how far from quasi-static a run is.
    double rate_transit_product = NAN;
    double swelling_rate        = NAN; ///< alpha of the run (used.prm)
  };

  /// DIR/samples/N: the paper's sample (seed 1) of N disks, prepared once
  /// (the embedded one for 1133); its sample/ directory.
  std::filesystem::path study_sample(const std::filesystem::path &dir, unsigned particles,
                                     std::ostream &log);

  /// The time step sweep on `particles` disks at the small-swelling rate
  /// (alpha = 1e-5 to alpha t = 0.006): fractions of the critical step,
  /// each against the run at the smallest fraction / 2.
  std::vector<SweepPoint> time_step_sweep(const std::filesystem::path &dir, unsigned particles,
                                          const std::vector<double> &fractions, std::ostream &log);

  /// The swelling rate sweep on `particles` disks to alpha t = 0.006.
  std::vector<SweepPoint> swelling_rate_sweep(const std::filesystem::path &dir, unsigned particles,
                                              const std::vector<double> &rates, std::ostream &log);

  /// The paper's swelling scene (alpha = 2e-6) on samples of each size.
  std::vector<SweepPoint> sample_size_sweep(const std::filesystem::path &dir,
                                            const std::vector<unsigned> &sizes, std::ostream &log);

  /// The DEM part of `study work-precision` (study_work_precision_dem.cc):
  /// the three sweeps, their report section (charts, captions, table) and
  /// the conclusion in words.
  /// A dynamic run of the rate sweep against the quasi-static method's run
  /// of the same sample, read on the load alpha t: relative differences.
  struct MethodDifference
  {
    double alpha = NAN, E = NAN, R = NAN, first_break = NAN, wall_s = NAN;
  };

  struct DemWorkPrecision
  {
    std::vector<SweepPoint> points;
    std::vector<MethodDifference> against_quasi_static; ///< the rate sweep's, fastest first
    double                  quasi_static_wall_s = NAN;
    std::string             section, conclusion;
  };
  DemWorkPrecision dem_work_precision(const std::filesystem::path &dir,
                                      const std::vector<unsigned> &sizes, std::ostream &log);

  /// The points of a sweep as CSV (one row each).
  void write_sweep_csv(std::ostream &out, const std::vector<SweepPoint> &points);
} // namespace swellcheck::studies
