// The continuum stage: the three models of a scene, written to
// DIR/SCENE/continuum/ (profiles.csv, radius.csv, findings.json).
#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/dem_data.h"
#include "rundir/errors.h"
#include "pipeline/pipeline.h"
#include "rundir/sample_files.h"

#include "continuum/solve_all.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>
#include <stdexcept>

namespace swellcheck::pipeline
{
  void write_continuum_results(const rundir::RunDirectory &directory, const continuum::Results &results)
  {
    directory.write("continuum/profiles.csv", [&](std::ostream &out) {
      rundir::CsvWriter csv(out, {"model", "t", "r_over_R", "sigma_rr", "sigma_tt"});
      for (const auto &row : results.profiles)
        csv.row({row.model, row.t, row.r_over_R, row.sigma_rr, row.sigma_tt});
    });
    directory.write("continuum/radius.csv", [&](std::ostream &out) {
      rundir::CsvWriter csv(out, {"model", "t", "R"});
      for (const auto &row : results.radius)
        csv.row({row.model, row.t, row.R});
    });
    nlohmann::json findings = nlohmann::json::array();
    for (const auto &finding : results.findings)
      findings.push_back(
        {{"name", finding.name}, {"value", finding.value}, {"explanation", finding.explanation}});
    nlohmann::json statistics = nlohmann::json::array();
    for (const auto &s : results.statistics)
      statistics.push_back({{"model", s.model},
                            {"setting", s.setting},
                            {"relative_tolerance", s.relative_tolerance},
                            {"fixed_step_size", s.fixed_step_size},
                            {"cells", s.cells},
                            {"degree", s.degree},
                            {"steps", s.steps},
                            {"rhs_evaluations", s.rhs_evaluations},
                            {"linear_solves", s.linear_solves},
                            {"newton_iterations", s.newton_iterations},
                            {"krylov_iterations", s.krylov_iterations},
                            {"wall_seconds", s.wall_seconds},
                            {"sigma_rr_relative_error", s.sigma_rr_relative_error},
                            {"radius_relative_error", s.radius_relative_error}});
    directory.write("continuum/findings.json", [&](std::ostream &out) {
      out << nlohmann::json{{"findings", findings}, {"integrators", statistics}}.dump(2) << '\n';
    });
  }

  continuum::Parameters continuum_parameters_of_run(const Scene &scene, const rundir::RunDirectory &directory,
                                                    std::string *source)
  {
    continuum::Parameters parameters = scene.continuum_parameters();
    if (source)
      *source = "scene";
    const auto sample  = directory.path("sample/sample.json");
    const auto elastic = directory.path("dem/elastic_test.json");
    if (scene.get("Continuum", "use sample moduli") != "true")
      return parameters;
    if (std::filesystem::exists(sample))
      parameters.initial_radius =
        rundir::read_sample_information(rundir::read_text_file(sample), sample.string()).at("R0").get<double>();
    if (std::filesystem::exists(elastic))
      {
        const rundir::ElasticTest test    = rundir::read_elastic_test(directory.path("dem"));
        parameters.youngs_modulus = test.moduli.youngs;
        parameters.poisson_ratio  = test.moduli.poisson;
        if (source)
          *source = "the sample's elastic test (dem/elastic_test.json)";
      }
    return parameters;
  }

  continuum::Parameters continuum_parameters_of_run(const SceneRun &run, std::string *source)
  {
    return continuum_parameters_of_run(run.scene, run.directory, source);
  }

  void run_continuum_stage(const SceneRun &run)
  {
    continuum::Results results;
    std::string        source;
    const auto         parameters = continuum_parameters_of_run(run, &source);
    if (source != "scene")
      if (const std::string why = continuum::inadmissible_moduli(
            parameters.youngs_modulus, parameters.poisson_ratio, parameters.plane);
          !why.empty())
        {
          // The sample's own moduli are no elastic material: a finding of
          // the model, which compare turns into a failed check, not bad input.
          run.directory.write("continuum/findings.json", [&](std::ostream &out) {
            out << nlohmann::json{{"findings", nlohmann::json::array()},
                                  {"integrators", nlohmann::json::array()},
                                  {"inadmissible_sample_moduli", why}}
                     .dump(2)
                << '\n';
          });
          *run.log << "  continuum: not solved: the sample's elastic test gives no admissible "
                      "material: " << why << '\n';
          return;
        }
    try
      {
        results = continuum::solve_all(parameters);
      }
    catch (const std::invalid_argument &error)
      {
        throw rundir::InputError(run.scene.source() + ": " + error.what());
      }
    write_continuum_results(run.directory, results);
    *run.log << "  continuum: E = " << parameters.youngs_modulus << ", nu = "
             << parameters.poisson_ratio << " (from " << source << "), R0 = "
             << parameters.initial_radius << ", " << results.profiles.size() << " profile rows, "
             << results.findings.size() << " findings\n";
  }
} // namespace swellcheck::pipeline
