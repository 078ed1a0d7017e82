// The lesson page (DIR/lesson/index.html, `swellcheck lesson`): steps that
// build on each other, each with the runs it shows (the force network over
// the snapshots, moved through by a slider and a play button) and questions
// to predict before the answer, computed from the run, is revealed. One
// self-contained page: the data ride in it as JSON, drawn by vanilla
// JavaScript on canvases; no network, no library.
#pragma once

#include "reports/report_inputs.h"

#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::reports
{
  struct LessonRun
  {
    std::string                  id;      ///< unique in the page (letters, digits, '-')
    std::string                  caption; ///< HTML
    std::vector<SnapshotPicture> snapshots;
    /// Each kept snapshot's row in dem/snapshots.csv (empty: every row, in
    /// order), and the run's number of snapshots (0: snapshots.size()).
    std::vector<std::size_t>     snapshot_numbers;
    std::size_t                  snapshots_in_run = 0;
    std::vector<double>          radius_t, radius_over_R0; ///< R(t)/R0 (dem/snapshots.csv)
    double                       centre_x = 0.0, centre_y = 0.0, R0 = 1.0; ///< the sample's
    /// The continuum's profiles to draw beside the coarse-grained ones: the
    /// rate-exact solution at E = 1 (continuum/profiles.csv) at its output
    /// times, drawn at a snapshot's time t from the nearest output time t_k
    /// scaled by t / t_k (the stress grows linearly in alpha t to first
    /// order) and by `continuum_E`; none if empty.
    struct ContinuumProfile
    {
      double              t = 0.0;
      std::vector<double> r_over_R, sigma_rr, sigma_tt;
    };
    std::vector<ContinuumProfile> continuum;
    double                        continuum_E = 1.0;
    double                        normal_yield_force = 1e-3; ///< f_n^y, the tension histogram's unit
    double                        first_break_time = -1.0;   ///< < 0: none (dem/breaks.csv's first row)
    std::vector<BrokenBond>       breaks;                    ///< dem/breaks.csv: drawn once broken
  };

  /// The coarse-graining widget: the stress profiles sigma_rr(r), sigma_tt(r)
  /// of one snapshot of a run computed in the page from its bonds (Love-Weber
  /// over annuli, the normal forces), with a slider for the annulus width and
  /// the standard error between eight sectors.
  struct LessonCoarseGraining
  {
    std::string run_id;   ///< a run of the page
    std::size_t snapshot = 0; ///< the snapshot shown first; the run's slider moves it
  };

  struct LessonQuestion
  {
    std::string question; ///< HTML
    std::string answer;   ///< HTML, from the run
  };

  struct LessonStep
  {
    std::string                 id;    ///< the step's anchor
    std::string                 title;
    std::string                 text;  ///< HTML
    std::vector<LessonRun>      runs;
    std::vector<LessonCoarseGraining> coarse_graining;
    /// Histograms of the bonds' tensile forces -f_n at one snapshot of a run
    /// (run_id, snapshot), over f_n^y, with the mean and the strongest marked.
    std::vector<LessonCoarseGraining> tension_histograms;
    std::string                 figures; ///< HTML (inline SVG figures), after the runs
    std::vector<LessonQuestion> questions;
  };

  /// The whole page. Every step's runs are drawn from the embedded data;
  /// the page's URL fragment may set a run's snapshot (#RUN=K) so that a
  /// browser test can move a slider by script.
  std::string lesson_page_html(const std::vector<LessonStep> &steps, const std::string &version);

  /// A run directory's snapshots (with their disks and contacts), R(t)/R0
  /// and the sample's centre and R0, as a slider draws them. Every snapshot
  /// if `element_budget` is 0; otherwise as many as fit in that many disks
  /// and contacts in all (two at least), spread evenly over the run and
  /// always holding the final state and the last snapshot before the first
  /// break, so that a page of a large sample stays a page.
  LessonRun read_lesson_run(const std::filesystem::path &scene_directory, const std::string &id,
                            const std::string &caption, std::size_t element_budget = 0);

  /// The rows of a run's `count` snapshots that a page keeps when only
  /// `kept` fit: the last, `before_first_break`, then evenly spread ones
  /// (round(i (count - 1) / (kept - 1))), in ascending order; all if
  /// kept >= count, two at least.
  std::vector<std::size_t> snapshots_within_budget(std::size_t count, std::size_t kept,
                                                   std::size_t before_first_break);

  /// The coarse-graining widget of `cg` (its canvas and annulus-width slider).
  std::string coarse_graining_html(const LessonCoarseGraining &cg);

  /// The rate-exact profiles of DIR/SCENE/continuum/profiles.csv (E = 1)
  /// into `run`, to be drawn at E (LessonRun::continuum).
  void add_continuum_profiles(LessonRun &run, const std::filesystem::path &scene_directory, double E);

  /// One run's snapshot slider: its network canvas, play button, slider,
  /// label and R(t) chart (HTML); drawn by snapshot_sliders_script().
  std::string snapshot_slider_html(const LessonRun &run);

  /// The data of `runs` (JSON in a script element) and the script that
  /// draws every snapshot slider and coarse-graining widget of the page.
  std::string snapshot_sliders_script(const std::vector<const LessonRun *> &runs);

  /// `page` (a whole page from html_page) with the sliders' style sheet in
  /// its head.
  std::string with_snapshot_slider_style(std::string page);

  /// The data of one run as the page embeds it (JSON, positions and forces
  /// rounded to what a drawing needs), to measure the page's size.
  std::string lesson_run_json(const LessonRun &run);
} // namespace swellcheck::reports
