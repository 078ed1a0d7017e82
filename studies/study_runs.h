// The members of a study: variants of one base scene, each run through the
// sample, dem and compare stages in its own directory RUNS/NAME/, with the
// DEM wall time measured; and the pieces of the study pages. Shared by the
// studies (studies.h), so that a variant is written, run and read one way.
#pragma once

#include "pipeline/mutation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <vector>
#include <map>
#include <string>

namespace swellcheck::studies
{
  struct StudyMember
  {
    std::string           name;
    std::filesystem::path directory; ///< RUNS/NAME
    bool                  pass       = false; ///< every check passed
    double                dem_wall_s = 0.0;   ///< wall time of the dem stage (s)
    nlohmann::json        summary;            ///< summary.json, when compared
    std::string           failure;            ///< why the run stopped; empty if it ran
    bool                  instability = false; ///< stopped by the DEM's instability detection
  };

  /// Writes BASE: an include of BASE-scene.prm, the scene's used.prm (every
  /// parameter, so that later changes of the built-in defaults do not move
  /// a study's base silently), and `extra` PRM text after it, which
  /// overrides it.
  void write_study_base(const std::filesystem::path &base, const std::string &scene,
                        const std::string &extra = "");

  /// Whether RUNS/NAME holds a member that finished without a failure (its
  /// study_member.json, written at its end, says none) for exactly the
  /// parameters that BASE with
  /// `overrides` and the command line's --set give now: its used.prm, every
  /// parameter resolved, the same text but for comments (whose header names
  /// the scene file's path, another for a member gathered from elsewhere). Writes RUNS/NAME.prm as
  /// run_study_member does. A member run by another build of swellcheck
  /// counts as finished (its dem/run.json names the build).
  bool finished_study_member(const std::filesystem::path &base, const std::string &overrides,
                             const std::filesystem::path &runs, const std::string &name);

  /// Writes RUNS/NAME.prm ("include BASE" and `overrides`, PRM text) and runs
  /// it: sample, dem (timed), compare. A run that stops with an error (an
  /// instability, a stage that throws) is a member with `failure` set, not
  /// an exception: in a sweep a failure is data.
  /// With `mutation`, the run is that wrong model (pipeline/mutation.h).
  /// The member's record (pass, DEM wall time, failure) is written to
  /// RUNS/NAME/study_member.json, for read_study_member.
  StudyMember run_study_member(const std::filesystem::path &base, const std::string &overrides,
                               const std::filesystem::path &runs, const std::string &name,
                               const pipeline::Mutation *mutation = nullptr);
  /// A member that run_study_member ran, here or on another rank
  /// (study_ranks.h), read back from RUNS/NAME/.
  StudyMember read_study_member(const std::filesystem::path &runs, const std::string &name);

  /// The largest deviation of the DEM radius from the continuum's
  /// parameter-free prediction before failure, over the predicted strain
  /// (summary.json "radius", from compare/scene_analysis.cc).
  double radius_error_over_strain(const StudyMember &member);

  /// The names of the counted (not advisory) checks a member failed, joined
  /// by `separator`; "stopped: WHY" for a member that stopped; empty if it
  /// passed.
  std::string failed_checks(const StudyMember &member, const std::string &separator = ", ");

  /// |E fitted (rate-exact) / E of the sample's own elastic test - 1|.
  double modulus_error(const StudyMember &member);

  /// A size trend y = a + b log10(N), least squares over every member's
  /// value (not the means; non-finite values left out), with b's 95%
  /// interval (Student's t at n - 2 degrees of freedom times its standard
  /// error, estimated from the residuals) and the size at which y would reach
  /// `target` if the trend held (NaN unless b is significantly positive).
  /// Fewer than three values or a single size: every field NaN.
  struct SizeTrend
  {
    double intercept = NAN, per_decade = NAN, per_decade_low = NAN, per_decade_high = NAN;
    double size_at_target = NAN;
    std::size_t points = 0;
  };
  SizeTrend size_trend(const std::vector<double> &sizes, const std::vector<double> &values, double target);

  /// A number on a study page or in its log: 3 significant digits.
  std::string study_number(double value);

  /// A log-log chart as inline SVG (ids prefixed with `id`): one line per
  /// key of `lines`, each "x y" rows; empty lines are left out.
  std::string log_log_chart_svg(const std::map<std::string, std::string> &lines,
                                const std::string &xlabel, const std::string &ylabel,
                                const std::string &id);
} // namespace swellcheck::studies
