// The sample stage: the bonded sample of a scene in DIR/SCENE/sample/,
// from Sample/directory, from the embedded default sample when it was made
// with the scene's Sample parameters, or prepared on the spot.
#include "rundir/csv_reader.h"
#include "pipeline/embedded_data.h"
#include "rundir/errors.h"
#include "pipeline/pipeline.h"
#include "rundir/sample_files.h"

#include "dem/sample_preparation.h"
#include "dem/simulation.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <ostream>

namespace swellcheck::pipeline
{
  namespace
  {
    nlohmann::json statistics_json(const dem::PreparedSample &prepared, const double wall_seconds)
    {
      const auto    &s = prepared.statistics;
      nlohmann::json stages = nlohmann::json::array();
      for (const auto &stage : prepared.stages)
        stages.push_back({{"name", stage.name},
                          {"criterion", stage.criterion},
                          {"steps", stage.steps},
                          {"time", stage.time},
                          {"unbalanced_ratio", stage.unbalanced_ratio},
                          {"kinetic_energy", stage.kinetic_energy}});
      return {{"solid_fraction", s.solid_fraction},
              {"solid_fraction_whole_circle", s.solid_fraction_whole},
              {"coordination", s.coordination},
              {"coordination_without_rattlers", s.coordination_without_rattlers},
              {"rattlers", s.rattlers},
              {"diameter_histogram",
               {{"edges", s.diameter_histogram_edges}, {"counts", s.diameter_histogram_counts}}},
              {"residual_unbalanced_force_ratio", prepared.residual_unbalanced_ratio},
              {"preparation_stages", stages},
              {"preparation_wall_s", wall_seconds}};
    }

    // The statistics sample.json gives; those it lacks (a sample written by
    // hand or by another program) computed from the sample, and said so.
    void print_statistics(std::ostream &log, const nlohmann::json &info, const dem::Sample &sample)
    {
      // Computed only if a key is missing (an O(N) pass over the sample).
      std::optional<dem::SampleStatistics> computed;
      const auto number = [&](const char *key, const auto &of) -> double {
        const auto found = info.find(key);
        if (found != info.end() && found->is_number())
          return found->get<double>();
        if (!computed)
          computed = dem::sample_statistics(sample);
        return of(*computed);
      };
      using Statistics = dem::SampleStatistics;
      log << "  sample: " << sample.particles.size() << " disks, " << sample.bonds.size()
          << " bonds, R0 = " << sample.initial_radius << ", solid fraction "
          << number("solid_fraction", [](const Statistics &s) { return s.solid_fraction; })
          << " (whole circle "
          << number("solid_fraction_whole_circle", [](const Statistics &s) { return s.solid_fraction_whole; })
          << "), coordination " << number("coordination", [](const Statistics &s) { return s.coordination; })
          << " ("
          << number("coordination_without_rattlers",
                    [](const Statistics &s) { return s.coordination_without_rattlers; })
          << " without " << number("rattlers", [](const Statistics &s) { return double(s.rattlers); })
          << " rattlers)";
      if (info.contains("residual_unbalanced_force_ratio") && info["residual_unbalanced_force_ratio"].is_number())
        log << ", residual unbalanced force " << info["residual_unbalanced_force_ratio"].get<double>()
            << " of the mean";
      if (info.contains("preparation_wall_s") && info["preparation_wall_s"].is_number())
        log << ", prepared in " << info["preparation_wall_s"].get<double>() << " s";
      if (computed)
        log << " (statistics sample.json lacks computed from the sample)";
      log << '\n';
    }
  } // namespace

  void run_prepare_stage(const SceneRun &run)
  {
    const dem::Parameters parameters = run.scene.dem_parameters();
    const auto            start      = std::chrono::steady_clock::now();
    dem::PreparedSample   prepared;
    try
      {
        prepared = dem::SamplePreparation(parameters.sample, parameters.contact).run();
      }
    catch (const std::invalid_argument &error)
      {
        throw rundir::InputError(run.scene.source() + ": " + error.what());
      }
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    admissible_simulation(run, prepared.sample, parameters); // before anything is written
    rundir::write_sample_directory(run.directory, prepared.sample, parameters.sample,
                           statistics_json(prepared, wall.count()));
    print_statistics(*run.log,
                     rundir::read_sample_information(
                       rundir::read_text_file(run.directory.path("sample/sample.json")),
                       run.directory.path("sample").string()),
                     prepared.sample);
  }

  void run_sample_stage(const SceneRun &run)
  {
    const dem::SampleParameters wanted    = run.scene.dem_parameters().sample;
    const std::string           directory = run.scene.get("Sample", "directory");
    rundir::SampleTexts                 texts;
    std::string                 origin;
    if (!directory.empty())
      {
        texts  = {rundir::read_text_file(std::filesystem::path(directory) / "particles.csv"),
                  rundir::read_text_file(std::filesystem::path(directory) / "bonds.csv"),
                  rundir::read_text_file(std::filesystem::path(directory) / "sample.json")};
        origin = directory; // read_sample() below refuses a bad or mismatched sample
      }
    else
      {
        const auto json = embedded_file("paper-sample/sample.json");
        const bool matches =
          json && rundir::read_sample_information(std::string(*json), "embedded sample")
                      .value("parameters", nlohmann::json{}) == rundir::sample_parameters_json(wanted);
        if (!matches)
          {
            *run.log << "  no embedded sample for these Sample parameters: preparing one\n";
            run_prepare_stage(run);
            return;
          }
        texts  = {std::string(*embedded_file("paper-sample/particles.csv")),
                  std::string(*embedded_file("paper-sample/bonds.csv")), std::string(*json)};
        origin = "the embedded default sample";
      }
    // The embedded files are checked like any; the scene's demands on the
    // sample before anything is written. The texts are consumed by the
    // reading (each freed once parsed), so that the admissibility check's
    // simulation does not sit beside them: they were a fifth of a
    // 100000-disk `dem` run's peak memory (24 of 112 MB).
    const std::string sample_json = texts.sample_json;
    const dem::Sample sample      = rundir::read_sample(std::move(texts), origin, wanted);
    admissible_simulation(run, sample, run.scene.dem_parameters());
    // Copied verbatim, one file at a time, so that the hash still holds (a
    // file altered since its reading fails the hash when the run reads it).
    for (const std::string name : {"particles.csv", "bonds.csv"})
      run.directory.write_text("sample/" + name,
                               directory.empty() ? std::string(*embedded_file("paper-sample/" + name))
                                                 : rundir::read_text_file(std::filesystem::path(directory) / name));
    run.directory.write_text("sample/sample.json", sample_json);
    *run.log << "  sample from " << origin << '\n';
    print_statistics(*run.log, rundir::read_sample_information(texts.sample_json, origin), sample);
  }

  dem::Sample read_run_sample(const SceneRun &run)
  {
    const auto directory = run.directory.path("sample");
    if (!std::filesystem::exists(directory / "sample.json"))
      run_sample_stage(run);
    return rundir::read_sample_directory(directory, run.scene.dem_parameters().sample);
  }
} // namespace swellcheck::pipeline
