// The compare stage: a finished run's DEM snapshots against the continuum,
// the fits of E, failure and cracks, and the checks; writes DIR/SCENE/
// compare/*.csv and summary.json (DESIGN.md section 3).
#include "rundir/dem_contract.h"
#include "rundir/check_json.h"
#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/dem_data.h"
#include "rundir/errors.h"
#include "pipeline/pipeline.h"
#include "pipeline/sample_moduli.h"
#include "rundir/json_file.h"
#include "rundir/sample_files.h"

#include "compare/paper_numbers.h"
#include "compare/check_table.h"
#include "compare/reproduction.h"
#include "compare/field_checks.h"
#include "compare/scene_analysis.h"
#include "continuum/paper_solution.h"
#include "continuum/rate_exact_solution.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <ostream>

namespace swellcheck::pipeline
{
  namespace
  {
    // The keys of sample.json that compare reads (docs/dem-contract.md):
    // one message naming the file and the key, not a JSON exception.
    void require_sample_keys(const nlohmann::json &sample, const std::filesystem::path &path)
    {
      const auto refuse = [&](const std::string &key, const std::string &expected) {
        throw rundir::InputError(path.string() + ": key '" + key + "' missing or not " + expected);
      };
      if (!sample.is_object())
        throw rundir::InputError(path.string() + ": expected a JSON object");
      if (!sample.contains("n_particles") || !sample["n_particles"].is_number_unsigned())
        refuse("n_particles", "a count of disks");
      if (!sample.contains("R0") || !sample["R0"].is_number() || !(sample["R0"].get<double>() > 0.0))
        refuse("R0", "a radius > 0");
      if (!sample.contains("centre") || !sample["centre"].is_array() || sample["centre"].size() != 2 ||
          !sample["centre"][0].is_number() || !sample["centre"][1].is_number())
        refuse("centre", "[x, y]");
    }

    // The elastic test is the sample's and the law's, not the engine's: a
    // run whose engine wrote none (docs/dem-contract.md) gets swellcheck's,
    // from its sample/ and the scene's contact law, in dem/elastic_test.json.
    // One that an earlier compare computed is computed again: the engine's
    // files, the sample or the scene may have changed since (a stale E
    // otherwise).
    void provide_elastic_test(const std::filesystem::path &dir, const rundir::RunDirectory &run,
                              const Scene &scene, std::ostream &log)
    {
      const auto path = dir / "dem/elastic_test.json";
      if (std::filesystem::exists(path))
        {
          const nlohmann::json written = rundir::read_json_file(path);
          if (!(written.is_object() && written.value("written_by", "") == "compare"))
            return;
        }
      const dem::Parameters parameters = scene.dem_parameters();
      const dem::Sample     sample     = rundir::read_sample_directory(dir / "sample", parameters.sample);
      const rundir::ElasticTest test =
        measure_sample_moduli(sample, parameters.contact, scene.compare_parameters().independent_test_strain);
      rundir::write_elastic_test(run, test, "compare");
      log << "  elastic test: dem/elastic_test.json not written by the DEM engine; computed from sample/ and the scene's "
             "contact law: E = "
          << test.moduli.youngs << ", nu = " << test.moduli.poisson << '\n';
    }

    // Who wrote the DEM files (summary.json's dem_engine; the report names it).
    nlohmann::json dem_engine_json(const rundir::DemEngine &engine)
    {
      return {{"name", engine.name},
              {"version", engine.version},
              {"dem_contract", engine.contract},
              {"method", engine.method}};
    }

    nlohmann::json read_json_if_exists(const std::filesystem::path &path)
    {
      if (!std::filesystem::exists(path))
        return nlohmann::json::object();
      return rundir::read_json_file(path);
    }

    void write_analysis_tables(const rundir::RunDirectory &run, const compare::SceneAnalysis &a)
    {
      run.write("compare/profiles.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"t", "R", "r_inner", "r_outer", "r_over_R", "sigma_rr", "sigma_tt",
                            "sigma_rt", "error_rr", "error_tt", "error_rt", "used_in_fit"});
        for (std::size_t k = 0; k < a.profiles.size(); ++k)
          {
            const auto &p    = a.profiles[k];
            const bool  used = std::count(a.fit_snapshots.begin(), a.fit_snapshots.end(), k) > 0;
            for (std::size_t i = 0; i < p.annuli.size(); ++i)
              {
                const auto &s = p.annuli[i];
                csv.row({p.time, p.radius, s.r_inner, s.r_outer, s.r_mean / p.radius, s.polar.xx,
                         s.polar.yy, 0.5 * (s.polar.xy + s.polar.yx), s.error_rr, s.error_tt,
                         s.error_rt, used && i + 1 < p.annuli.size()});
              }
          }
      });
      run.write("compare/radius.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"t", "R_over_R0_dem", "R_over_R0_dem_second_moment",
                            "R_over_R0_prediction"});
        for (const auto &r : a.radius)
          csv.row({r.time, r.measured_ratio, r.second_moment_ratio, r.predicted_ratio});
      });
      run.write("compare/stress_growth.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"t", "sigma_max_dem", "E_t", "tension_direct", "sigma_max_model_unit_E"});
        for (const auto &g : a.stress_growth)
          csv.row({g.time, g.measured, g.E_t, g.direct, g.model_unit});
      });
      // After each break, the cluster it joined as it stood then; every
      // cluster at the end.
      run.write("compare/crack_front.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"t", "cluster", "front_r_over_R", "cluster_breaks", "clusters"});
        for (const auto &f : a.cracks.front)
          csv.row({f.time, f.cluster, f.r_over_R, f.breaks, f.clusters});
      });
      run.write("compare/crack_clusters.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"cluster", "main", "first_t", "first_x", "first_y", "first_r_over_R",
                                    "breaks", "r_over_R_min", "r_over_R_max", "advance", "reach", "arms"});
        for (std::size_t k = 0; k < a.cracks.clusters.size(); ++k)
          {
            const auto &c = a.cracks.clusters[k];
            csv.row({k, k == a.cracks.main, c.first_time, c.first_position.x, c.first_position.y,
                     c.first_r_over_R, c.breaks.size(), c.r_over_R_min, c.r_over_R_max, c.advance,
                     c.reach, c.arms});
          }
      });
    }
    // The continuum curves the fits used (E = 1) at each fit time.
    void write_model_profiles(const rundir::RunDirectory &run, const compare::SceneAnalysis &a,
                              const compare::SceneInput &in)
    {
      constexpr int points = 20;
      run.write("compare/models.csv", [&](std::ostream &out) {
        rundir::CsvWriter csv(out, {"model", "t", "r_over_R", "sigma_rr", "sigma_tt"});
        for (const auto k : a.fit_snapshots)
          {
            const double t = a.profiles[k].time;
            for (const auto &[name, model] :
                 {std::pair<std::string, const compare::UnitStressModel *>{"rate-exact", &in.rate_exact},
                  {"paper", &in.paper}})
              for (int i = 0; i <= points; ++i)
                {
                  const double               x = double(i) / points;
                  const compare::UnitStress  s = (*model)(t, x);
                  csv.row({name, t, x, s.sigma_rr, s.sigma_tt});
                }
          }
      });
    }

    nlohmann::json timing_with_compare(const std::filesystem::path            &dir,
                                       const std::chrono::steady_clock::time_point start)
    {
      nlohmann::json timing = read_json_if_exists(dir / "timing.json");
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
      timing["compare_s"] = wall.count();
      double total        = 0.0;
      for (const auto &[key, value] : timing.items())
        if (key != "wall_s" && value.is_number())
          total += value.get<double>();
      timing["wall_s"] = total;
      return timing;
    }

    nlohmann::json sample_summary(const nlohmann::json &sample)
    {
      return {{"n_particles", sample.at("n_particles")},
              {"solid_fraction", sample.value("solid_fraction", 0.0)},
              {"coordination", sample.value("coordination", 0.0)},
              {"R0", sample.at("R0")},
              {"paper",
               {{"solid_fraction", compare::paper::solid_fraction},
                {"coordination", compare::paper::coordination}}}};
    }

    void log_claims(std::ostream &log, const std::vector<compare::Claim> &claims)
    {
      log << "  reproduction of the paper's numbers (not in the verdict):\n";
      for (const auto &c : claims)
        log << "    " << (c.reproduced ? "reproduced    " : "not reproduced") << "  " << c.claim
            << ": paper " << c.paper << ", this run " << c.value << " [" << c.low << ", " << c.high
            << "]\n";
    }

    // The uniform and single-particle scenes, and any scene at alpha = 0:
    // their own checks, no fits.
    bool compare_field_scene(const std::filesystem::path &dir, const rundir::RunDirectory &run,
                             const nlohmann::json &dem_engine,
                             const dem::Parameters &dem_parameters,
                             const nlohmann::json &sample,
                             const std::chrono::steady_clock::time_point start, std::ostream &log)
    {
      const auto snapshots = rundir::read_dem_snapshots(dir / "dem");
      std::vector<compare::Check> checks;
      std::optional<std::uint64_t> swelling_particle;
      const bool unloaded = dem_parameters.loading.swelling_rate == 0.0;
      if (unloaded)
        checks = compare::unloaded_checks(snapshots, rundir::read_dem_breaks(dir / "dem").size(),
                                          dem_parameters.contact.normal_yield_force);
      else if (dem_parameters.loading.field == dem::SwellingField::uniform)
        {
          compare::UniformFieldInput in;
          in.snapshots          = snapshots;
          in.swelling_rate      = dem_parameters.loading.swelling_rate;
          in.initial_radius     = sample.at("R0").get<double>();
          in.density            = dem_parameters.sample.density;
          in.solid_fraction     = sample.value("solid_fraction", 0.85);
          in.youngs_modulus     = rundir::read_elastic_test(dir / "dem").moduli.youngs;
          in.normal_yield_force = dem_parameters.contact.normal_yield_force;
          checks                = compare::uniform_field_checks(in);
        }
      else
        {
          // The particle the DEM swelled, as the DEM chose it.
          swelling_particle = rundir::read_swelling_particle(dir / "dem");
          checks            = compare::single_particle_checks(snapshots.back(), *swelling_particle,
                                                              dem_parameters.loading.swelling_rate);
        }
      for (const auto &c :
           unloaded ? compare::checks_not_applicable_to(
                        "unloaded", "a check of a loaded sample: at swelling rate 0 there is no stress "
                                    "profile, modulus, strength or crack to compare; the unloaded "
                                    "checks say what holds")
                    : compare::checks_not_applicable_to(
                        dem::to_string(dem_parameters.loading.field),
                        "a check of another swelling field (this one fits no profile and breaks no bond "
                        "by design)"))
        checks.push_back(c);
      nlohmann::json json_checks = nlohmann::json::array();
      for (const auto &c : checks)
        json_checks.push_back(rundir::check_to_json(c));
      const bool pass = compare::all_pass(checks);
      nlohmann::json summary = {{"scene", dir.filename().string()},
                                {"verdict", pass ? "pass" : "fail"},
                                {"field", dem::to_string(dem_parameters.loading.field)},
                                {"sample", sample_summary(sample)},
                                {"dem_engine", dem_engine},
                                {"checks", json_checks},
                                {"reproduction", nlohmann::json::array()},
                                {"timing", timing_with_compare(dir, start)}};
      if (swelling_particle)
        summary["swelling_particle"] = *swelling_particle;
      if (unloaded) // the report shows the force picture and the checks
        summary["analysis"] = {{"completed", false},
                               {"reason", "the swelling rate is zero: nothing loads the sample, so there is "
                                          "no continuum stress to compare with; the unloaded checks say "
                                          "what holds"}};
      run.write_text("summary.json", summary.dump(2) + "\n");
      log << "  compare (" << dem::to_string(dem_parameters.loading.field) << " field):\n";
      log_checks(log, checks);
      return pass;
    }
  } // namespace

  bool run_compare_stage(const std::filesystem::path &dir, std::ostream &log, const Mutation *mutation)
  {
    const auto   start = std::chrono::steady_clock::now();
    const Scene  scene = Scene::load((dir / "used.prm").string());
    const rundir::RunDirectory run(dir.parent_path(), dir.filename().string());
    run.invalidate_verdicts();
    // The DEM files against the contract, whoever wrote them, before any is read.
    const nlohmann::json dem_engine = dem_engine_json(rundir::check_dem_directory(dir / "dem"));
    const dem::Parameters dem_parameters = scene.dem_parameters();
    provide_elastic_test(dir, run, scene, log);
    const nlohmann::json sample = rundir::read_sample_information(
      rundir::read_text_file(dir / "sample/sample.json"), (dir / "sample").string());
    require_sample_keys(sample, dir / "sample/sample.json");
    if (dem_parameters.loading.field != dem::SwellingField::gradient || dem_parameters.loading.swelling_rate == 0.0)
      return compare_field_scene(dir, run, dem_engine, dem_parameters, sample, start, log);
    compare::SceneInput in;
    in.swelling_rate      = dem_parameters.loading.swelling_rate;
    in.initial_radius     = sample.at("R0").get<double>();
    in.centre             = {sample.at("centre")[0].get<double>(), sample.at("centre")[1].get<double>()};
    in.normal_yield_force = dem_parameters.contact.normal_yield_force;
    in.minimum_diameter   = dem_parameters.sample.minimum_diameter;
    in.parameters         = scene.compare_parameters();
    in.snapshots          = rundir::read_dem_snapshots(dir / "dem");
    in.breaks             = rundir::read_dem_breaks(dir / "dem");
    const rundir::ElasticTest elastic = rundir::read_elastic_test(dir / "dem");
    in.independent            = elastic.moduli;

    // The continuum at E = 1 (E is what the fits measure), with nu and R0
    // by the continuum stage's rule: the sample's under Continuum/use sample
    // moduli, else the scene's. compare/models.csv keeps these curves, which
    // the report draws.
    continuum::Parameters unit = continuum_parameters_of_run(scene, run, nullptr);
    unit.youngs_modulus        = 1.0;
    // The sample's own moduli must be an elastic material the continuum (the
    // scene's, not a mutant's) admits.
    const std::string inadmissible =
      continuum::inadmissible_moduli(elastic.moduli.youngs, elastic.moduli.poisson, unit.plane);
    if (mutation && mutation->continuum)
      mutation->continuum(unit);
    compare::Check admissible = compare::make_table_check("sample.elastic_test_admissible",
                                                          inadmissible.empty() ? 1.0 : 0.0, 1.0, 0.0);
    admissible.reason = inadmissible;
    const double first_break   = compare::first_break_time(in.breaks);
    std::vector<double> times;
    for (const auto &s : in.snapshots)
      if (s.time > 0.0)
        times.push_back(s.time);
    if (std::isfinite(first_break))
      times.push_back(first_break);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    // A run far from the model (too fast, unstable, past the blow-up of
    // R(t)) can leave the comparison nothing to compare: that is a failed
    // check with the reason, a summary and a report, never an exception.
    // The paper's reported numbers: the sample's statistics with the
    // scatter between sectors of the sample at t = 0 (inside one D_max of
    // the edge), the strength once the analysis has it.
    compare::ReproductionInput reproduction;
    reproduction.solid_fraction = sample.value("solid_fraction", NAN);
    reproduction.coordination   = sample.value("coordination", NAN);
    {
      double d_max = 0.0;
      for (const auto &d : in.snapshots.front().disks)
        d_max = std::max(d_max, d.diameter);
      reproduction.sectors = compare::sample_statistics_by_sector(
        in.snapshots.front().disks, in.snapshots.front().contacts, in.centre,
        in.initial_radius - d_max, 8);
    }
    const auto stop_with_failed_analysis = [&](const std::string &reason) {
      // Every check of the scene is listed, failed for the same reason.
      std::vector<compare::Check> checks = {compare::failed_table_check("compare.analysis", reason)};
      const std::string case_of_run = in.swelling_rate > 0.0 ? "swelling" : "shrinkage";
      for (const auto &spec : compare::check_table())
        if (spec.name == "sample.elastic_test_admissible")
          checks.push_back(admissible);
        else if (spec.scenes == "gradient" && spec.name != "compare.analysis" &&
                 (spec.variant.empty() || spec.variant == case_of_run))
          {
            if (in.parameters.elastic_only && spec.name.rfind("crack.", 0) == 0)
              checks.push_back(compare::not_applicable_table_check(
                spec.name, "the scene is elastic only (Compare/elastic only = true)", spec.variant));
            else
              checks.push_back(compare::failed_table_check(
                spec.name, "the comparison stopped before this check: see compare.analysis", spec.variant));
          }
      for (const auto &c : compare::checks_not_applicable_to(
             "gradient", "a check of another swelling field"))
        checks.push_back(c);
      reproduction.not_reached = "the comparison could not be completed: " + reason;
      nlohmann::json json_checks = nlohmann::json::array();
      for (const auto &c : checks)
        json_checks.push_back(rundir::check_to_json(c));
      const nlohmann::json summary = {{"scene", dir.filename().string()},
                                      {"verdict", "fail"},
                                      {"field", dem::to_string(dem_parameters.loading.field)},
                                      {"analysis", {{"completed", false}, {"reason", reason}}},
                                      {"sample", sample_summary(sample)},
                                      {"dem_engine", dem_engine},
                                      {"checks", json_checks},
                                      {"reproduction", rundir::claims_to_json(compare::reproduction_table(reproduction))},
                                      {"timing", timing_with_compare(dir, start)}};
      run.write_text("summary.json", summary.dump(2) + "\n");
      log << "  compare: the comparison could not be completed:\n";
      log_checks(log, checks);
      return false;
    };
    if (!inadmissible.empty())
      return stop_with_failed_analysis("the sample's elastic test gives no admissible material: " +
                                       inadmissible);
    std::optional<continuum::RateExactSolution> reference;
    try
      {
        reference = continuum::solve_rate_exact(unit, times);
      }
    catch (const std::exception &error)
      {
        return stop_with_failed_analysis(std::string("the rate-exact solution at the DEM's times: ") +
                                         error.what());
      }
    std::map<double, const continuum::RateExactSnapshot *> at_time;
    for (std::size_t k = 0; k < times.size(); ++k)
      at_time[times[k]] = &reference->snapshots[k];
    in.rate_exact = [&at_time](const double t, const double x) {
      const auto found = at_time.find(t);
      if (found == at_time.end())
        throw std::logic_error("compare: no rate-exact solution at t = " + std::to_string(t));
      const auto s = found->second->stress_at_r_over_R(std::clamp(x, 0.0, 1.0));
      return compare::UnitStress{s.sigma_rr, s.sigma_tt};
    };
    in.paper = [&unit](const double t, const double x) {
      const auto s = continuum::paper_stress(unit, t, x);
      return compare::UnitStress{s.sigma_rr, s.sigma_tt};
    };
    in.radius_ratio_prediction = [&unit](const double t) {
      return continuum::paper_radius(unit, t) / unit.initial_radius;
    };
    const auto tensile_series = rundir::tensile_force_series(dir / "dem");
    if (!tensile_series.empty() && tensile_series.front().first == 0.0)
      in.reference_max_tensile_force = tensile_series.front().second.strongest;
    if (std::isfinite(first_break))
      in.tensile_forces_at_failure = rundir::tensile_forces_before(tensile_series, first_break);
    if (mutation && mutation->compare)
      mutation->compare(in);
    {
      // A run that ended before its first break: when was it to come? The
      // largest bond tension grows linearly in time from the force-free
      // reference state, so t f_n^y / f_max(t) at the last series row.
      const auto &[t_last, forces] = tensile_series.back();
      in.run_end_time             = std::max(t_last, in.snapshots.back().time);
      if (forces.strongest > 0.0)
        in.expected_first_break_time = t_last * in.normal_yield_force / forces.strongest;
    }

    compare::SceneAnalysis a;
    try
      {
        a = compare::analyse_scene(in);
      }
    catch (const std::exception &error)
      {
        return stop_with_failed_analysis(error.what());
      }
    write_analysis_tables(run, a);
    write_model_profiles(run, a, in);
    a.checks.insert(a.checks.begin() + 1, admissible);
    // Every check of the table is listed: those of the other fields as not
    // applicable.
    for (const auto &c : compare::checks_not_applicable_to("gradient", "a check of another swelling field"))
      a.checks.push_back(c);
    reproduction.failed      = a.failed;
    reproduction.not_reached = a.not_reached;
    reproduction.strength    = a.strength;
    reproduction.E           = a.fit_rate_exact.E;
    reproduction.E_low       = a.fit_rate_exact.ci95_low;
    reproduction.E_high      = a.fit_rate_exact.ci95_high;
    reproduction.first_break = first_break;
    reproduction.failure_zone = a.failure_zone;
    for (const auto &[t, forces] : tensile_series)
      reproduction.force_ratio_history.push_back({t, forces.strongest / forces.mean});
    const std::vector<compare::Claim> claims = compare::reproduction_table(reproduction);

    // summary.json, last.
    nlohmann::json checks = nlohmann::json::array();
    for (const auto &c : a.checks)
      checks.push_back(rundir::check_to_json(c));
    nlohmann::json findings = nlohmann::json::array();
    for (const auto &f : a.findings)
      findings.push_back({{"name", f.name}, {"value", f.value}, {"explanation", f.explanation}});
    const nlohmann::json timing = timing_with_compare(dir, start);
    const bool      pass    = compare::all_pass(a.checks);
    nlohmann::json  summary = {
      {"scene", dir.filename().string()},
      {"verdict", pass ? "pass" : "fail"},
      {"field", dem::to_string(dem_parameters.loading.field)},
      {"sample", sample_summary(sample)},
      {"dem_engine", dem_engine},
      {"fit",
       {{"E", a.fit_rate_exact.E},
        {"E_ci95", {a.fit_rate_exact.ci95_low, a.fit_rate_exact.ci95_high}},
        {"E_paper", a.fit_paper.E},
        {"E_paper_ci95", {a.fit_paper.ci95_low, a.fit_paper.ci95_high}},
        {"E_independent", elastic.moduli.youngs},
        {"nu_independent", elastic.moduli.poisson},
        {"relative_rms_residual", a.fit_rate_exact.relative_rms_residual},
        {"fit_times", [&] {
           std::vector<double> t;
           for (const auto k : a.fit_snapshots)
             t.push_back(a.profiles[k].time);
           return t;
         }()}}},
      {"radius",
       {{"max_relative_error", a.radius_max_relative_error},
        {"predicted_strain", a.radius_predicted_strain}}},
      {"checks", checks},
      {"reproduction", rundir::claims_to_json(claims)},
      {"findings", findings},
      {"continuum", read_json_if_exists(dir / "continuum/findings.json").value("findings", nlohmann::json::array())},
      {"timing", timing}};
    if (a.failed)
      {
        summary["strength"] = {{"sigma_y", a.strength.sigma_y},
                               {"sigma_th", a.strength.sigma_th},
                               {"ratio", a.strength.ratio},
                               {"force_ratio", a.strength.force_ratio},
                               {"force_ratio_sample", a.strength.force_ratio_sample},
                               {"failure_zone",
                                {{"x", a.failure_zone.centre.x},
                                 {"y", a.failure_zone.centre.y},
                                 {"radius", a.failure_zone.radius},
                                 {"tensile_bonds", a.failure_zone.tensile_forces.size()},
                                 {"mean_tensile_force", a.failure_zone.mean()},
                                 {"strongest_tensile_force", a.failure_zone.strongest}}},
                               {"n_c", a.control_volume.contacts_per_area},
                               {"mean_branch_length", a.control_volume.mean_branch_length},
                               {"paper", {{"ratio", compare::paper::strength_ratio}, {"force_ratio", compare::paper::force_ratio}}}};
        summary["crack"] = {{"initiation", a.crack.place},
                            {"initiation_r_over_R", a.crack.r_over_R},
                            {"initiation_time", a.crack.time},
                            {"breaks", in.breaks.size()}};
        // The first break's cluster, the main crack and the others.
        const auto cluster_json = [](const compare::CrackCluster &c) {
          return nlohmann::json{{"breaks", c.breaks.size()},     {"first_t", c.first_time},
                                {"first_r_over_R", c.first_r_over_R}, {"r_over_R_min", c.r_over_R_min},
                                {"r_over_R_max", c.r_over_R_max}, {"advance", c.advance},
                                {"reach", c.reach},               {"arms", c.arms}};
        };
        summary["crack"]["first_cluster"] = cluster_json(a.cracks.clusters.front());
        summary["crack"]["main_crack"] = a.cracks.main == compare::CrackAnalysis::none
                                           ? nlohmann::json(nullptr)
                                           : cluster_json(a.cracks.clusters[a.cracks.main]);
        summary["crack"]["clusters"] = a.cracks.clusters.size();
      }
    run.write_text("summary.json", summary.dump(2) + "\n");

    log << "  compare: E = " << a.fit_rate_exact.E << " [" << a.fit_rate_exact.ci95_low << ", "
        << a.fit_rate_exact.ci95_high << "] against rate-exact, E_paper = " << a.fit_paper.E
        << ", E_independent = " << elastic.moduli.youngs << '\n';
    log_checks(log, a.checks);
    log_claims(log, claims);
    return pass;
  }

  void log_checks(std::ostream &log, const std::vector<compare::Check> &checks)
  {
    for (const auto &c : checks)
      {
        if (!c.applicable)
          {
            log << "    n/a   " << c.name << ": " << c.reason << '\n';
            continue;
          }
        log << "    " << (c.pass ? "pass" : "FAIL") << (c.advisory ? " (advisory)" : "") << "  "
            << c.name << " = " << c.value
            << " (reference " << c.reference << ", tolerance " << c.tolerance << ", "
            << compare::to_string(c.kind) << ")";
        if (!c.reason.empty())
          log << ": " << c.reason;
        log << '\n';
      }
  }
} // namespace swellcheck::pipeline
