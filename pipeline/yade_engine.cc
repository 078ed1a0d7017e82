#include "pipeline/yade_engine.h"

#include "pipeline/embedded_data.h"
#include "rundir/child_process.h"
#include "rundir/dem_contract.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"
#include "rundir/version.h"

#include "dem/simulation.h"
#include "dem/swelling.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace swellcheck::pipeline
{
  namespace
  {
    /// The last `lines` lines of a text file, for an error message.
    std::string tail_of(const std::filesystem::path &file, const std::size_t lines)
    {
      std::ifstream            in(file);
      std::vector<std::string> kept;
      for (std::string line; std::getline(in, line);)
        {
          kept.push_back(line);
          if (kept.size() > lines)
            kept.erase(kept.begin());
        }
      std::string text;
      for (const auto &line : kept)
        text += "\n    " + line;
      return text;
    }
  } // namespace

  std::string yade_script(const SceneRun &run, const dem::Sample &sample)
  {
    const dem::Parameters parameters = run.scene.dem_parameters();
    // The same admission as the DEM stage's, and its time step.
    const double time_step = admissible_simulation(run, sample, parameters)->time_step();
    const dem::Particles &p = sample.particles;
    std::int64_t swelling_particle = -1;
    if (parameters.loading.field == dem::SwellingField::single_particle)
      swelling_particle = parameters.loading.particle >= 0
                            ? parameters.loading.particle
                            : std::int64_t(p.id[dem::nearest_particle(p, sample.centre_x, sample.centre_y)]);
    const dem::ContactParameters &c = parameters.contact;
    const nlohmann::json values = {
      {"normal_stiffness", c.normal_stiffness},
      {"tangential_stiffness", c.tangential_stiffness},
      {"rotational_stiffness", c.rotational_stiffness},
      {"normal_yield_force", c.normal_yield_force},
      {"tangential_yield_force", c.tangential_yield_force},
      {"yield_moment", c.yield_moment},
      {"damping_ratio", c.damping_ratio},
      {"friction", c.friction},
      {"density", parameters.sample.density},
      {"swelling_rate", parameters.loading.swelling_rate},
      {"swelling_field", dem::to_string(parameters.loading.field)},
      {"swelling_particle", swelling_particle},
      {"centre", {sample.centre_x, sample.centre_y}},
      {"R0", sample.initial_radius},
      {"time_step", time_step},
      {"end_time", parameters.integration.end_time},
      {"end_condition", dem::to_string(parameters.integration.end_condition)},
      {"series_interval", parameters.integration.series_interval},
      {"snapshot_times", parameters.integration.snapshot_times},
      {"crack_through_centre_radius", parameters.integration.crack_through_centre_radius},
    };
    if (parameters.loading.diameter_exponent != 0.0)
      throw rundir::InputError(run.scene.source() + ": a swelling that depends on the diameter (a mutant of "
                                                    "`swellcheck study mutants`) has no YADE export");
    if (parameters.loading.mass_follows_diameter)
      throw rundir::InputError(run.scene.source() + ": Loading/mass follows diameter = true: the YADE export "
                                                    "keeps the mass (expected false)");
    nlohmann::json particles = nlohmann::json::array(), bonds = nlohmann::json::array();
    for (std::size_t k = 0; k < p.size(); ++k)
      particles.push_back({p.id[k], p.x[k], p.y[k], p.diameter[k]});
    for (std::size_t k = 0; k < sample.bonds.size(); ++k)
      bonds.push_back({p.id[sample.bonds.i[k]], p.id[sample.bonds.j[k]]});
    const nlohmann::json sample_info = rundir::read_json_file(run.directory.path("sample/sample.json"));
    const nlohmann::json data = {
      {"scene", run.scene.name()},
      {"sample_hash", sample_info.value("hash", "")},
      {"exported_by", rundir::version_line()},
      {"parameters", values},
      {"particles", particles},
      {"bonds", bonds},
    };
    // JSON in a Python raw string: no ' may end it early (\u0027 in strings
    // is the same JSON), and no backslash-quote pair can occur unescaped.
    std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string safe;
    for (const char ch : text)
      safe += ch == '\'' ? std::string("\\u0027") : std::string(1, ch);
    const auto script = embedded_yade_file("yade/run_scene.py");
    if (!script)
      throw std::logic_error("pipeline/yade/run_scene.py was not embedded in the binary");
    std::string result(*script);
    const std::string placeholder = "@DATA@";
    const auto        at          = result.find(placeholder);
    if (at == std::string::npos)
      throw std::logic_error("pipeline/yade/run_scene.py has no @DATA@ placeholder");
    result.replace(at, placeholder.size(), safe);
    return "# Written by swellcheck " + rundir::version_line() + " for the scene " + run.scene.name() + " (" +
           std::to_string(p.size()) + " disks, " + std::to_string(sample.bonds.size()) + " bonds).\n" +
           result;
  }

  std::filesystem::path run_export_yade_stage(const SceneRun &run)
  {
    const dem::Sample sample = read_run_sample(run);
    const std::string script = yade_script(run, sample);
    run.directory.write_text("yade/run_scene.py", script);
    const auto path = run.directory.path("yade/run_scene.py");
    *run.log << "  YADE script: " << path.string() << " (run: yade -n -x -j1 " << path.string() << ")\n";
    return path;
  }

  std::string yade_command()
  {
    if (const char *chosen = std::getenv("SWELLCHECK_YADE"); chosen && *chosen)
      return chosen;
    if (const char *path = std::getenv("PATH"))
      {
        std::stringstream directories(path);
        for (std::string directory; std::getline(directories, directory, ':');)
          if (!directory.empty() && ::access((std::filesystem::path(directory) / "yade").c_str(), X_OK) == 0)
            return (std::filesystem::path(directory) / "yade").string();
      }
    return "";
  }

  void run_yade_dem_stage(const SceneRun &run)
  {
    const std::string yade = yade_command();
    if (yade.empty())
      throw rundir::NotBuiltYet("yade is not installed (Debian: apt-get install yade; or set SWELLCHECK_YADE)");
    const auto dem = run.directory.path("dem");
    // An earlier run's files go first: a run that fails leaves none.
    std::filesystem::remove_all(dem);
    const auto script = run_export_yade_stage(run);
    const auto log    = run.directory.path("yade/yade.log");
    // YADE writes its files staged beside dem/ and renames them at the end.
    const auto start  = std::chrono::steady_clock::now();
    const int  status = rundir::run_child_process(yade, {"-n", "-x", "-j1", script.string(), "--out", dem.string()}, log);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    if (status != 0)
      throw std::runtime_error("yade failed (exit status " +
                               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ") on " +
                               script.string() + "; the end of " + log.string() + ":" + tail_of(log, 12));
    const rundir::DemEngine engine = rundir::check_dem_directory(dem);
    const std::string last_line = tail_of(log, 1);
    *run.log << "  " << engine.name << " " << engine.version << ":" << last_line << " (" << wall.count()
             << " s with start-up)\n";
  }
} // namespace swellcheck::pipeline
