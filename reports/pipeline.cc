#include "reports/pipeline.h"

#include "reports/errors.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <ostream>
#include <set>

namespace swellcheck::reports
{
  SceneRun begin_scene_run(const std::string &scene_name, const std::filesystem::path &out,
                           std::ostream &log)
  {
    Scene        scene = Scene::load(scene_name);
    RunDirectory directory(out, scene.name());
    directory.invalidate_summary();
    directory.write_text("used.prm", scene.used_prm());
    return SceneRun{std::move(scene), std::move(directory), &log};
  }

  void run_continuum_stage(const SceneRun &)
  {
    throw NotBuiltYet("the continuum models are not built yet (issue 5: continuum)");
  }

  void run_compare_stage(const std::filesystem::path &)
  {
    throw NotBuiltYet("the comparison layer is not built yet (issue 6: compare)");
  }

  void run_report_stage(const std::filesystem::path &)
  {
    throw NotBuiltYet("the HTML report is not built yet (issue 7: verification report)");
  }

  std::vector<std::filesystem::path> scene_directories(const std::filesystem::path &dir)
  {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir))
      throw InputError(dir.string() + ": no such run directory (expected DIR/used.prm, "
                                      "or DIR/SCENE/used.prm for each scene)");
    if (fs::is_regular_file(dir / "used.prm"))
      return {dir};
    std::vector<fs::path> found;
    for (const auto &entry : fs::directory_iterator(dir))
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "used.prm"))
        found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    if (found.empty())
      throw InputError(dir.string() + ": not a run directory (no used.prm in it or in any "
                                      "subdirectory; run `swellcheck dem SCENE --out DIR` first)");
    return found;
  }

  int run_verify(const std::vector<std::string> &scene_names,
                 const std::filesystem::path    &out,
                 std::ostream                   &log)
  {
    // Every scene is read before anything runs: bad input stops the whole
    // verification at once, with nothing written.
    for (const auto &name : scene_names)
      Scene::load(name);

    struct Stage
    {
      std::string                            name;
      std::vector<std::string>               needs;
      std::function<void(const SceneRun &)> run;
    };
    const std::vector<Stage> stages = {
      {"sample", {}, run_sample_stage},
      {"dem", {"sample"}, run_dem_stage},
      {"continuum", {}, run_continuum_stage},
      {"compare", {"dem", "continuum"},
       [](const SceneRun &run) { run_compare_stage(run.directory.root()); }},
      {"report", {"compare"}, [](const SceneRun &run) { run_report_stage(run.directory.root()); }},
    };

    std::map<std::string, std::string> not_built; // stage -> why
    std::size_t                        index = 0;
    for (const auto &name : scene_names)
      {
        ++index;
        const SceneRun        run = begin_scene_run(name, out, log);
        std::set<std::string> unavailable;
        for (const auto &stage : stages)
          {
            log << "[" << index << "/" << scene_names.size() << " " << run.scene.name() << "] "
                << stage.name << ": " << std::flush;
            std::string missing;
            for (const auto &need : stage.needs)
              if (unavailable.count(need))
                missing += (missing.empty() ? "" : ", ") + need;
            if (!missing.empty())
              {
                unavailable.insert(stage.name);
                log << "skipped (needs " << missing << ")\n";
                continue;
              }
            const auto start = std::chrono::steady_clock::now();
            try
              {
                stage.run(run);
                const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
                log << "done in " << wall.count() << " s\n";
              }
            catch (const NotBuiltYet &error)
              {
                unavailable.insert(stage.name);
                not_built[stage.name] = error.what();
                log << "not built yet\n";
              }
          }
      }

    if (!not_built.empty())
      {
        log << "verify: incomplete, these stages are not built yet:\n";
        for (const auto &[stage, why] : not_built)
          log << "  " << stage << ": " << why << '\n';
        log << "verify: parameters written to " << out.string() << "/SCENE/used.prm\n";
        return exit_status::not_built_yet;
      }
    return exit_status::success;
  }
} // namespace swellcheck::reports
