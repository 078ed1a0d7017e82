// The HTML report of one scene (DIR/SCENE/report/index.html): the verdict
// and checks, the paper's figures drawn from the run, the strength, the
// moduli, the continuum findings, parameters, versions and timings.
#pragma once

#include "reports/lesson_page.h"

#include <nlohmann/json.hpp>

#include <string>

namespace swellcheck::reports
{
  /// A drawn figure (SVG as gnuplot wrote it) and the numbers its caption
  /// quotes.
  struct SceneFigures
  {
    std::string sample_svg;
    double      sample_time = 0.0;
    std::string forces_svg;
    double      forces_time = 0.0, largest_normal_force = 0.0;
    std::string crack_svg;
    double      crack_time = 0.0;
    std::string profiles_svg; ///< empty if no snapshot was used in the fit
    double      profiles_continuum_time = 0.0;
    std::string radius_svg;
    std::string growth_svg;
    double      growth_slope = 0.0, growth_intercept = 0.0, growth_r_squared = 0.0;
    std::string engines_radius_svg, engines_sigma_svg; ///< both engines (engines.json); empty if none
    std::string engines_reference_crack_svg;           ///< swellcheck's crack pattern beside this run's
  };

  struct SceneReport
  {
    std::string    scene;    ///< the scene directory's name
    nlohmann::json summary;  ///< summary.json
    std::string    used_prm; ///< used.prm
    std::string    version;  ///< rundir::version_text()
    SceneFigures   figures;
    /// engines.json when another engine's run is set beside swellcheck's
    /// (pipeline/engine_side_by_side.h); null otherwise.
    nlohmann::json engines;
    /// The run's snapshots for the slider of the section "over time" (one
    /// run; empty: no section).
    std::vector<LessonRun> over_time;
  };

  /// The whole page, self-contained (figures as inline SVG).
  std::string scene_report_html(const SceneReport &report);
  /// A reproduction table (summary.json's `reproduction` array, or a
  /// study's) as an HTML table: claim, paper, value, interval, status,
  /// where the interval comes from and the reason.
  std::string reproduction_table_html(const nlohmann::json &claims);
  /// False when summary.json says the comparison stopped (analysis.completed
  /// false): its report shows the checks, the sample and the final state.
  bool comparison_completed(const nlohmann::json &summary);
} // namespace swellcheck::reports
