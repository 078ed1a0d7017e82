// Two DEM engines on the same scene and sample, side by side: the agreement
// checks between swellcheck's own DEM (the reference) and another engine's
// run (e.g. YADE through pipeline/yade_engine.h), each with its tolerance
// and, for a difference beyond it, the explanation of where it comes from.
#pragma once

#include "compare/check.h"

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace swellcheck::compare
{
  /// What the side-by-side reads of one engine's compared run.
  struct EngineRunNumbers
  {
    std::string engine;            ///< "swellcheck 0.1.0 (...)", "yade Yade 2023.02a"
    std::string verdict;           ///< summary.json's
    std::string yield_rule;        ///< "zeta" (swellcheck's surface) or "native" (the engine's own)
    double      E = 0.0;           ///< fitted against the rate equations' solution
    double      E_independent = 0.0;
    double      strength_ratio = 0.0; ///< sigma_th / sigma_y at crack initiation
    double      force_ratio = 0.0;    ///< strongest / mean tensile force, failure zone
    bool        broke = false;     ///< at least one break
    double      first_break_time = 0.0, first_break_x = 0.0, first_break_y = 0.0;
    double      first_break_r_over_R = 0.0;
    std::uint64_t first_break_i = 0, first_break_j = 0;
    std::string crack_initiation;  ///< "center" or "edge"
    double      crack_advance = 0.0; ///< of the main crack, in R
    std::size_t breaks = 0;
    /// Every broken bond (smaller id, larger id), in order of time (dem/breaks.csv).
    std::vector<std::pair<std::uint64_t, std::uint64_t>> broken_bonds;
    std::vector<double> radius_t, radius;       ///< R(t)/R0 (compare/radius.csv)
    std::vector<double> sigma_t, sigma_max;     ///< sigma_max(t) (compare/stress_growth.csv)
    /// The bonds' normal forces f_n in one snapshot that both runs have
    /// (the last before the first break, or the last of a run without
    /// one), by bond (smaller id, larger id); empty if there is none.
    std::map<std::pair<std::uint64_t, std::uint64_t>, double> bond_forces;
    double      bond_forces_time = 0.0;
    double      wall_s = 0.0;      ///< the DEM stage's
    double      steps = 0.0;
    double      particles = 0.0;
  };

  /// The agreement checks of `other` against `reference` (swellcheck's DEM
  /// on the same sample); `minimum_diameter` scales the distance between
  /// the first breaks, `law_order` = f_n^y / (E_n D_min), the laws'
  /// second-order difference, sets the quasi-static tolerances (ten times),
  /// and the bond forces are compared in units of the largest one or of
  /// `normal_yield_force` (f_n^y) if that is larger. The checks of the
  /// quasi-static response (E, R(t), sigma_max(t), the bond forces, the
  /// first break's time and bond, the strength and force ratios, the
  /// crack's starting side) count; those of the cascade after the first
  /// break (its extent, the number of breaks, their order) are advisory.
  std::vector<Check> engine_agreement(const EngineRunNumbers &reference, const EngineRunNumbers &other,
                                      double minimum_diameter, double law_order, double normal_yield_force);

  /// How many of `a`'s breaks, from the first on, `b` broke in the same order.
  std::size_t breaks_in_the_same_order(const std::vector<std::pair<std::uint64_t, std::uint64_t>> &a,
                                       const std::vector<std::pair<std::uint64_t, std::uint64_t>> &b);

  /// The largest |b(t) - a(t)| over a's times up to `until` (b interpolated
  /// linearly, a's times outside b's range skipped), over the largest |a(t) -
  /// offset| there; NaN if no time is common.
  double largest_relative_difference(const std::vector<double> &a_t, const std::vector<double> &a,
                                     const std::vector<double> &b_t, const std::vector<double> &b,
                                     double until, double offset);
} // namespace swellcheck::compare
