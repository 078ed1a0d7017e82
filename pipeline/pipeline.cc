#include "pipeline/pipeline.h"

#include "rundir/check_json.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"
#include "reports/run_index.h"
#include "pipeline/engine_side_by_side.h"
#include "pipeline/yade_engine.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

#include <unistd.h>
#include <chrono>
#include <functional>
#include <map>
#include <ostream>
#include <set>

namespace swellcheck::pipeline
{
  SceneRun begin_scene_run(const std::string &scene_name, const std::filesystem::path &out,
                           std::ostream &log)
  {
    return begin_scene_run(scene_name, out, log, "");
  }

  namespace
  {
    std::vector<std::string> &overrides_of_process()
    {
      static std::vector<std::string> overrides;
      return overrides;
    }
  } // namespace

  void use_scene_overrides(std::vector<std::string> overrides)
  {
    overrides_of_process() = std::move(overrides);
  }

  const std::vector<std::string> &scene_overrides()
  {
    return overrides_of_process();
  }

  std::string engine_run_name(const std::string &scene_name, const std::string &engine)
  {
    return engine == "swellcheck" ? scene_name : scene_name + "-" + engine;
  }

  SceneRun begin_scene_run(const std::string &scene_name, const std::filesystem::path &out,
                           std::ostream &log, const std::string &run_suffix)
  {
    Scene        scene = Scene::load(scene_name, scene_overrides());
    rundir::require_writable_directory(out, "--out");
    rundir::RunDirectory directory(out, scene.name() + run_suffix);
    directory.invalidate_verdicts();
    directory.write_text("used.prm", scene.used_prm());
    // A progress bar only where a person watches: standard error on a terminal.
    const bool terminal = &log == &std::cerr && ::isatty(STDERR_FILENO) == 1;
    return SceneRun{std::move(scene), std::move(directory), &log, terminal};
  }



  void run_reports(const std::filesystem::path &dir)
  {
    const auto scenes = scene_directories(dir);
    for (const auto &scene_directory : scenes)
      run_report_stage(scene_directory);
    if (scenes.size() != 1 || scenes.front() != dir)
      reports::write_run_index(dir, scenes);
  }

  std::vector<std::filesystem::path> scene_directories(const std::filesystem::path &dir)
  {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir))
      throw rundir::InputError(dir.string() + ": no such run directory (expected DIR/used.prm, "
                                      "or DIR/SCENE/used.prm for each scene)");
    if (fs::is_regular_file(dir / "used.prm"))
      return {dir};
    std::vector<fs::path> found;
    for (const auto &entry : fs::directory_iterator(dir))
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "used.prm"))
        found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    if (found.empty())
      throw rundir::InputError(dir.string() + ": not a run directory (no used.prm in it or in any "
                                      "subdirectory; run `swellcheck dem SCENE --out DIR` first)");
    return found;
  }

  void check_verify_scenes(const std::vector<std::string> &scene_names, const std::filesystem::path &out)
  {
    // Every scene is read before anything runs: bad input stops the whole
    // verification at once, with nothing written.
    // Two scenes of one name would write one run directory.
    std::map<std::string, std::string> run_of; // run name -> the scene that gives it
    for (const auto &name : scene_names)
      {
        const Scene scene = Scene::load(name, scene_overrides());
        const auto [it, added] = run_of.emplace(scene.name(), name);
        if (!added)
          throw rundir::InputError("scenes '" + it->second + "' and '" + name + "' would both write " +
                                   (out / scene.name()).string() +
                                   "; rename one of the files (a run is named by its scene file's stem)");
      }
    rundir::require_writable_directory(out, "--out");
  }

  void write_verify_index(const std::filesystem::path &out)
  {
    const auto all_scenes = scene_directories(out);
    if (all_scenes.size() != 1 || all_scenes.front() != out)
      reports::write_run_index(out, all_scenes);
  }

  int run_verify(const std::vector<std::string> &scene_names,
                 const std::filesystem::path    &out,
                 std::ostream                   &log,
                 const VerifyOptions            &options)
  {
    check_verify_scenes(scene_names, out);

    bool                     all_checks_pass = true;
    std::vector<std::string> not_reproduced; // "SCENE: claim"
    struct Stage
    {
      std::string                            name;
      std::vector<std::string>               needs;
      std::function<void(const SceneRun &)> run;
    };
    // The compare and report stages of swellcheck's run and of another
    // engine's: a failed check counts in the exit status.
    const auto compare_counted = [&](const SceneRun &run) {
      if (!run_compare_stage(run.directory.root(), *run.log))
        all_checks_pass = false;
    };
    const auto report = [](const SceneRun &run) { run_report_stage(run.directory.root()); };
    const std::vector<Stage> stages = {
      {"sample", {}, run_sample_stage},
      {"dem", {"sample"}, run_dem_stage},
      {"continuum", {}, run_continuum_stage},
      {"compare", {"dem", "continuum"},
       [&](const SceneRun &run) {
         compare_counted(run);
         if (options.require_reproduction)
           {
             const auto summary_file = run.directory.path("summary.json");
             for (const auto &claim :
                  rundir::claims_from_json(rundir::read_json_file(summary_file), summary_file.string()))
               if (!claim.reproduced)
                 not_reproduced.push_back(run.scene.name() + ": " + claim.claim);
           }
       }},
      {"report", {"compare"}, report},
    };

    // Another engine's run of the scene, beside swellcheck's, on its sample.
    const std::filesystem::path *reference_run = nullptr;
    const std::vector<Stage> engine_stages = {
      {"sample", {},
       [&](const SceneRun &run) {
         namespace fs = std::filesystem;
         const fs::path own = *reference_run / "sample";
         if (!fs::is_regular_file(own / "sample.json"))
           return run_sample_stage(run);
         fs::remove_all(run.directory.path("sample"));
         fs::copy(own, run.directory.path("sample"), fs::copy_options::recursive);
         *run.log << "  sample: swellcheck's, copied from " << own.string() << '\n';
       }},
      {"dem", {"sample"}, run_yade_dem_stage},
      {"continuum", {}, run_continuum_stage},
      {"compare", {"dem", "continuum"}, compare_counted},
      {"side by side", {"compare"},
       [&](const SceneRun &run) {
         if (!std::filesystem::is_regular_file(*reference_run / "summary.json"))
           throw rundir::NotBuiltYet("swellcheck's own run " + reference_run->string() + " has no summary.json");
         if (!run_side_by_side_stage(*reference_run, run.directory.root(), *run.log))
           all_checks_pass = false;
       }},
      {"report", {"compare"}, report},
    };

    std::map<std::string, std::string> not_built; // stage -> why
    std::size_t                        index = 0;
    for (const auto &name : scene_names)
      {
        ++index;
        const std::size_t label = options.first_label - 1 + index;
        const std::size_t total = options.label_total ? options.label_total : scene_names.size();
        const auto run_stages = [&](const SceneRun &run, const std::vector<Stage> &which, const std::string &tag) {
          std::set<std::string> unavailable;
          nlohmann::json timing = nlohmann::json::object();
          for (const auto &stage : which)
            {
              const std::string prefix = "[" + std::to_string(label) + "/" + std::to_string(total) + " " +
                                         run.scene.name() + tag + "] " + stage.name;
              std::string missing;
              for (const auto &need : stage.needs)
                if (unavailable.count(need))
                  missing += (missing.empty() ? "" : ", ") + need;
              if (!missing.empty())
                {
                  unavailable.insert(stage.name);
                  log << prefix << ": skipped (needs " << missing << ")\n";
                  continue;
                }
              log << prefix << " ...\n" << std::flush;
              const auto start = std::chrono::steady_clock::now();
              try
                {
                  stage.run(run);
                  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
                  log << prefix << ": done in " << wall.count() << " s\n";
                  timing[stage.name + "_s"] = wall.count();
                  if (stage.name != "compare" && stage.name != "report" && stage.name != "side by side")
                    run.directory.write_text("timing.json", timing.dump(2) + "\n");
                }
              catch (const rundir::NotBuiltYet &error)
                {
                  unavailable.insert(stage.name);
                  not_built[stage.name + tag] = error.what();
                  log << prefix << ": not built yet\n";
                }
            }
        };
        const SceneRun run = begin_scene_run(name, out, log);
        run_stages(run, stages, "");
        if (options.engine != "swellcheck")
          {
            const std::filesystem::path own = run.directory.root();
            reference_run = &own;
            const std::string suffix = engine_run_name("", options.engine);
            run_stages(begin_scene_run(name, out, log, suffix), engine_stages, " " + options.engine);
            reference_run = nullptr;
          }
      }

    // The pages over every scene of DIR, those of earlier runs included.
    if (options.write_index)
      write_verify_index(out);

    if (!not_built.empty())
      {
        log << "verify: incomplete, these stages are not built yet:\n";
        for (const auto &[stage, why] : not_built)
          log << "  " << stage << ": " << why << '\n';
        log << "verify: parameters written to " << out.string() << "/SCENE/used.prm\n";
        return rundir::exit_status::not_built_yet;
      }
    if (!not_reproduced.empty())
      {
        log << "verify: --require-reproduction: " << not_reproduced.size()
            << " claims of the paper not reproduced:\n";
        for (const auto &claim : not_reproduced)
          log << "  " << claim << '\n';
      }
    return all_checks_pass && not_reproduced.empty() ? rundir::exit_status::success
                                                     : rundir::exit_status::failure;
  }
} // namespace swellcheck::pipeline
