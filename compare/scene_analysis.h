// The comparison of one scene: the DEM's coarse-grained stress profiles,
// radius, failure and cracks against the continuum, the fits of E, and the
// checks that make the verdict. Reads plain data only: the pipeline
// fills SceneInput from the run directory and the continuum module.
#pragma once

#include "compare/check.h"
#include "compare/coarse_grained_stress.h"
#include "compare/contact_network.h"
#include "compare/crack_clusters.h"
#include "compare/elastic_moduli.h"
#include "compare/failure_analysis.h"
#include "compare/modulus_fit.h"
#include "compare/parameters.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace swellcheck::compare
{
  /// sigma_rr and sigma_tt of a continuum model at E = 1.
  struct UnitStress
  {
    double sigma_rr = 0.0, sigma_tt = 0.0;
  };
  using UnitStressModel = std::function<UnitStress(double t, double r_over_R)>;

  struct DemSnapshot
  {
    double                     time = 0.0;
    /// R(t) as the DEM measures it (its one producer, dem/simulation.cc):
    /// the mean edge distance r_i + D_i/2 to the sample centre of the outer
    /// ring (the disks whose edge is within D_max of R0 at t = 0), scaled to
    /// R0 at t = 0 (dem/snapshots.csv, column R).
    double                     radius = 0.0;
    std::vector<Disk>          disks;
    std::vector<std::uint64_t> ids; ///< the disks' global ids
    std::vector<ContactForce> contacts;
  };

  /// A swelling (alpha > 0) or shrinkage (alpha < 0) scene with a gradient field.
  struct SceneInput
  {
    double              swelling_rate      = 0.0; ///< alpha
    double              initial_radius     = 0.0; ///< R0 of the sample
    Point               centre;
    double              normal_yield_force = 0.0; ///< f_n^y
    double              minimum_diameter   = 1.0; ///< D_min: the unit of Compare/inner radius and annulus width
    Parameters          parameters;
    std::vector<DemSnapshot> snapshots; ///< by time; the first at t = 0
    std::vector<BreakEvent>  breaks;
    /// Strongest and mean tensile normal force of the intact bonds just before
    /// the first break (dem/series.csv).
    TensileForces tensile_forces_at_failure;
    UnitStressModel              rate_exact; ///< the solution of the rate equations, E = 1
    UnitStressModel              paper;      ///< the paper's Eq. 8, E = 1
    std::function<double(double)> radius_ratio_prediction; ///< R(t) / R0, parameter-free
    ElasticModuli                independent; ///< from the separate elastic test
    /// The DEM run's last time, and when its first break was to be expected
    /// (the largest bond tension extrapolated linearly to f_n^y; NaN if the
    /// run had no tension): what a run that never broke says.
    double run_end_time             = 0.0;
    double expected_first_break_time = NAN;
    /// The largest bond tension at t = 0 (dem/series.csv's first row, NaN
    /// if it is not at t = 0): the reference state's.
    double reference_max_tensile_force = NAN;
  };

  /// One DEM profile.
  struct ProfileSnapshot
  {
    double                     time = 0.0;
    double                     radius = 0.0; ///< R(t): R0 times the edge ring's radius ratio (sample_radius.h)
    std::vector<AnnulusStress> annuli;
  };

  struct RadiusPoint
  {
    double time = 0.0;
    double measured_ratio = 1.0;      ///< edge ring, R(t)/R(0): the checked one
    double second_moment_ratio = 1.0; ///< second-moment radius ratio, reported
    double predicted_ratio = 1.0;
  };

  /// The largest tension sigma_max at one time: from that snapshot's own fit
  /// of E (the paper's way, "by virtue of the fits"), and read directly in
  /// the annulus where the continuum puts the maximum (the central disk on
  /// swelling, the outermost fitted annulus on shrinkage).
  struct StressGrowthPoint
  {
    double time       = 0.0;
    double measured   = 0.0; ///< E_t x model_unit
    double E_t        = 0.0; ///< this snapshot's fit of E against rate-exact
    double direct     = 0.0; ///< tension read in the annulus of the maximum
    double model_unit = 0.0; ///< the rate-exact sigma_max at E = 1
  };

  struct Finding
  {
    std::string name;
    double      value = 0.0;
    std::string explanation;
  };

  struct SceneAnalysis
  {
    bool                            swelling = true;
    std::vector<ProfileSnapshot>    profiles;     ///< every snapshot
    std::vector<std::size_t>        fit_snapshots; ///< indices into profiles used by the fits
    ModulusFit                      fit_rate_exact, fit_paper;
    ElasticModuli                   independent;
    std::vector<RadiusPoint>        radius;
    std::vector<StressGrowthPoint>  stress_growth;
    LinearFit                       stress_growth_line;
    bool                            failed = false; ///< a bond broke
    CrackInitiation                 crack;
    CrackAnalysis                   cracks; ///< the first break's cluster over time, and every cluster
    ContactStatistics               control_volume;
    FailureZone                     failure_zone; ///< about the first break, Compare/inner radius
    Strength                        strength;
    double                          sigma_tt_zero_crossing = 0.0; ///< r/R where the fitted sigma_tt changes sign
    /// R(t) against its prediction before failure: the largest |R_dem - R_pred| / R_pred, and
    /// the predicted radial strain R_pred/R0 - 1 at the last snapshot before failure.
    double radius_max_relative_error = 0.0, radius_predicted_strain = 0.0;
    std::vector<Check>              checks;
    /// Why there is no failure to analyse (no bond broke, or the scene is
    /// elastic only); empty when a bond broke. The crack checks and the
    /// reproduction table give this reason.
    std::string                     not_reached;
    std::vector<Finding>            findings;
  };

  /// The whole comparison. Throws std::invalid_argument if the input cannot
  /// be compared (no snapshot before the first break, a zero rate, ...).
  SceneAnalysis analyse_scene(const SceneInput &input);
} // namespace swellcheck::compare
