// The stages of a run (sample, dem, continuum, compare, report) and the
// verification that runs them in order for each scene.
#pragma once

#include "pipeline/mutation.h"
#include "rundir/run_directory.h"
#include "pipeline/scene.h"

#include "compare/check.h"
#include "continuum/parameters.h"
#include "dem/sample.h"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  class Simulation;
}

namespace swellcheck::pipeline
{
  /// A scene loaded for a run, with its directory DIR/SCENE.
  struct SceneRun
  {
    Scene         scene;
    rundir::RunDirectory  directory;
    std::ostream *log; ///< progress and statistics
    bool progress_bar = false; ///< the log is a terminal: long stages draw a progress bar
    /// A wrong model for `swellcheck study mutants` (pipeline/mutation.h); none otherwise.
    const Mutation *mutation = nullptr;
  };

  /// Loads the scene, and readies DIR/SCENE for a stage that changes its
  /// results: removes a stale summary.json and writes used.prm.
  SceneRun begin_scene_run(const std::string &scene, const std::filesystem::path &out,
                           std::ostream &log);
  /// The same for the run DIR/SCENE<suffix> of another engine (e.g.
  /// "-yade": verify --engine yade keeps swellcheck's DIR/SCENE beside it).
  SceneRun begin_scene_run(const std::string &scene, const std::filesystem::path &out, std::ostream &log,
                           const std::string &run_suffix);

  // One function per stage. Each throws NotBuiltYet while its machinery
  // does not exist, InputError on bad input.

  /// Prepares the scene's sample (dem/sample_preparation.h) into DIR/SCENE/sample/.
  void run_prepare_stage(const SceneRun &run);
  /// DIR/SCENE/sample/ from Sample/directory, the embedded default sample
  /// (when made with the scene's Sample parameters), or prepared.
  void run_sample_stage(const SceneRun &run);
  /// The run's sample, acquired by run_sample_stage() if it has none yet.
  dem::Sample read_run_sample(const SceneRun &run);
  /// The scene's DEM simulation on `sample` with `parameters`, once every
  /// demand the scene makes of its sample holds (Loading/particle among its
  /// ids, a step count within bounds, room for the elastic test and for
  /// Compare's annuli); otherwise rundir::InputError naming the key. The
  /// sample stage calls it before it writes anything, the DEM stage to run.
  std::unique_ptr<dem::Simulation> admissible_simulation(const SceneRun &run, const dem::Sample &sample,
                                                         const dem::Parameters &parameters);
  void run_dem_stage(const SceneRun &run);
  void run_continuum_stage(const SceneRun &run);
  /// The continuum parameters of a run: the scene's, with the sample's R0,
  /// E and nu when the run has them and Continuum/use sample moduli is set.
  /// `source` (if given) says where E came from.
  continuum::Parameters continuum_parameters_of_run(const SceneRun &run, std::string *source);
  /// The same for the scene of DIR/SCENE: the one rule by which both the
  /// continuum stage and the compare stage (at E = 1) choose nu and R0.
  continuum::Parameters continuum_parameters_of_run(const Scene &scene,
                                                    const rundir::RunDirectory &directory,
                                                    std::string *source);
  /// Returns true if every check passed.
  bool run_compare_stage(const std::filesystem::path &scene_directory, std::ostream &log,
                         const Mutation *mutation = nullptr);
  /// The checks as compare prints them: one line each, pass or FAIL.
  void log_checks(std::ostream &log, const std::vector<compare::Check> &checks);
  /// DIR/SCENE/report/index.html from a compared run (report_stage.cc).
  void run_report_stage(const std::filesystem::path &scene_directory);
  /// `swellcheck report DIR`: the report of each scene of DIR, and, when DIR
  /// holds scenes, DIR/index.html and DIR/checks.xml (run_index.h).
  void run_reports(const std::filesystem::path &dir);

  /// The scene directories a `compare` or `report` DIR stands for: DIR itself
  /// if it holds used.prm, else each of its subdirectories that does.
  std::vector<std::filesystem::path> scene_directories(const std::filesystem::path &dir);

  /// Threads of the DEM's loops from now on (0: every core); its results
  /// have the same bits for any count (dem/threads.h).
  void use_threads(unsigned threads);

  /// Values set over every scene this process loads for a run (the command
  /// line's --set Section/key=value, Scene::load); none by default.
  void use_scene_overrides(std::vector<std::string> overrides);
  const std::vector<std::string> &scene_overrides();

  /// Cores this process may run on.
  unsigned available_cores();

  struct VerifyOptions
  {
    /// Count the reproduction table in the exit status too: a claim of the
    /// paper's that is not reproduced fails the verification (it never
    /// does by default: the verdict is the verification checks').
    bool require_reproduction = false;
    /// Write DIR/index.html and DIR/checks.xml at the end (a run that is one
    /// of several side by side leaves them to the run that started it).
    bool write_index = true;
    /// The scenes' place in the progress lines "[i/n SCENE]": the first is
    /// number first_label of label_total (0: of this run's own scenes).
    std::size_t first_label = 1, label_total = 0;
    /// The DEM engine: "swellcheck", or "yade", which runs each scene by
    /// YADE too (DIR/SCENE-yade, pipeline/yade_engine.h) on swellcheck's
    /// sample and sets the two side by side (engine_side_by_side.h); the
    /// exit status then counts the YADE run's verdict and the agreement.
    std::string engine = "swellcheck";
  };

  /// The run directory name of an engine's run of a scene: SCENE for
  /// swellcheck's, SCENE-ENGINE for another's.
  std::string engine_run_name(const std::string &scene_name, const std::string &engine);

  /// What run_verify checks before anything runs: every scene loads, no two
  /// write one run directory, and DIR is writable; throws InputError.
  void check_verify_scenes(const std::vector<std::string> &scenes, const std::filesystem::path &out);

  /// DIR/index.html and DIR/checks.xml over every scene of DIR (earlier
  /// runs' included), unless DIR is itself one scene's directory.
  void write_verify_index(const std::filesystem::path &out);

  /// Runs every stage for each scene; returns the exit status (0 only if
  /// every stage ran and every check passed, and with require_reproduction
  /// every claim was reproduced). Progress goes to `log`.
  int run_verify(const std::vector<std::string> &scenes,
                 const std::filesystem::path    &out,
                 std::ostream                   &log,
                 const VerifyOptions            &options = {});
} // namespace swellcheck::pipeline
