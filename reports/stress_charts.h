// Charts of the comparison (the paper's Figs. 5 and 6) from the compare
// and continuum tables of a run, as gnuplot charts.
#pragma once

#include "rundir/csv_reader.h"
#include "reports/gnuplot_chart.h"

#include <string>
#include <vector>

namespace swellcheck::reports
{
  /// Normalised stresses sigma / sigma_max against r/R (Fig. 5): the DEM
  /// annuli used in the fit (compare/profiles.csv, used_in_fit = 1) with
  /// their standard errors, and the rate-exact and paper curves the fits
  /// used (compare/models.csv, E = 1, at the fit times). sigma_max is the
  /// largest tension of the rate-exact model at the same time: for the DEM
  /// E_independent times compare/stress_growth.csv's
  /// sigma_max_model_unit_E. The continuum curves are drawn at one time,
  /// `continuum_time` (set here): the fit time nearest the middle of the
  /// fit times.
  struct ProfileChart
  {
    GnuplotChart chart;
    double       continuum_time = 0.0;
    std::size_t  fit_times      = 0; ///< 0: nothing to draw
  };
  ProfileChart stress_profile_chart(const rundir::CsvTable &dem_profiles, const rundir::CsvTable &model_profiles,
                                    const rundir::CsvTable &stress_growth, double independent_E);

  /// R(t)/R0 of the DEM (edge ring and second moment) against the
  /// parameter-free prediction (compare/radius.csv); a dashed line at the
  /// first break if `first_break` is finite (Fig. 6).
  GnuplotChart radius_chart(const rundir::CsvTable &radius, double first_break);

  /// sigma_max(t) of the DEM (per-snapshot fits, and read in the annulus of
  /// the maximum) with its least-squares line, and the rate-exact sigma_max
  /// at E_independent (compare/stress_growth.csv).
  struct GrowthChart
  {
    GnuplotChart chart;
    double       slope = 0.0, intercept = 0.0, r_squared = 0.0;
  };
  GrowthChart stress_growth_chart(const rundir::CsvTable &stress_growth, double independent_E);

  /// One engine's series for engines_chart: its name and (t, value) pairs.
  struct EngineSeries
  {
    std::string         engine;
    std::vector<double> t, values;
  };
  /// The same quantity of several engines' runs against t, one line each
  /// (the side-by-side section: R(t)/R0, sigma_max(t)).
  GnuplotChart engines_chart(const std::vector<EngineSeries> &series, const std::string &ylabel);

  /// The largest tension max(-sigma_rr, -sigma_tt, 0) of the continuum
  /// model `model` at time `t` in a table of model profiles
  /// (continuum/profiles.csv, compare/models.csv; compression positive).
  double largest_tension(const rundir::CsvTable &continuum_profiles, const std::string &model, double t);
} // namespace swellcheck::reports
