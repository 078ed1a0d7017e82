#include "reports/study_runs.h"

#include "reports/csv_reader.h"
#include "reports/errors.h"
#include "reports/pipeline.h"
#include "reports/run_directory.h"
#include "reports/scene.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace swellcheck::reports
{
  void write_study_base(const std::filesystem::path &base, const std::string &scene,
                        const std::string &extra)
  {
    write_file_atomically(base, [&](std::ostream &o) { o << Scene::load(scene).used_prm() << extra; });
  }

  StudyMember run_study_member(const std::filesystem::path &base, const std::string &overrides,
                               const std::filesystem::path &runs, const std::string &name)
  {
    StudyMember member;
    member.name        = name;
    member.directory   = runs / name;
    const auto scene   = runs / (name + ".prm");
    write_file_atomically(scene, [&](std::ostream &o) {
      o << "include " << std::filesystem::absolute(base).string() << '\n' << overrides;
    });
    std::ostringstream quiet;
    const SceneRun     run = begin_scene_run(scene.string(), runs, quiet);
    try
      {
        run_sample_stage(run);
        const auto start = std::chrono::steady_clock::now();
        run_dem_stage(run);
        member.dem_wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        member.pass    = run_compare_stage(run.directory.root(), quiet);
        member.summary = nlohmann::json::parse(read_text_file(run.directory.path("summary.json")));
      }
    catch (const InputError &)
      {
        throw; // a study's own scene is wrong: not data
      }
    catch (const std::exception &error)
      {
        member.failure = error.what();
      }
    return member;
  }

  namespace
  {
    const nlohmann::json *check_of(const StudyMember &member, const std::string &name)
    {
      if (!member.summary.contains("checks"))
        return nullptr;
      for (const auto &c : member.summary.at("checks"))
        if (c.at("name") == name)
          return &c;
      return nullptr;
    }
  } // namespace

  double radius_error_over_strain(const StudyMember &member)
  {
    const auto *c = check_of(member, "radius.max_relative_error");
    if (!c || !(c->at("tolerance").get<double>() > 0.0))
      return NAN;
    return 0.1 * c->at("value").get<double>() / c->at("tolerance").get<double>();
  }

  double modulus_error(const StudyMember &member)
  {
    if (!member.summary.contains("fit"))
      return NAN;
    const auto &fit = member.summary.at("fit");
    return std::abs(fit.at("E").get<double>() / fit.at("E_independent").get<double>() - 1.0);
  }
} // namespace swellcheck::reports
