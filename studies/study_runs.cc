#include "studies/study_runs.h"

#include "dem/numerical_instability.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "pipeline/pipeline.h"
#include "rundir/run_directory.h"
#include "pipeline/scene.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace swellcheck::studies
{
  void write_study_base(const std::filesystem::path &base, const std::string &scene,
                        const std::string &extra)
  {
    // The scene's parameters in a file of their own, included, so that the
    // study's extra settings override them (a key may be set once per file).
    auto scene_file = base;
    scene_file.replace_filename(base.stem().string() + "-scene.prm");
    rundir::write_file_atomically(scene_file, [&](std::ostream &o) { o << pipeline::Scene::load(scene).used_prm(); });
    rundir::write_file_atomically(base, [&](std::ostream &o) {
      o << "include " << std::filesystem::absolute(scene_file).string() << '\n' << extra;
    });
  }

  namespace
  {
    /// RUNS/NAME.prm: BASE included, `overrides` over it.
    std::filesystem::path write_member_scene(const std::filesystem::path &base, const std::string &overrides,
                                             const std::filesystem::path &runs, const std::string &name)
    {
      const auto scene = runs / (name + ".prm");
      rundir::write_file_atomically(scene, [&](std::ostream &o) {
        o << "include " << std::filesystem::absolute(base).string() << '\n' << overrides;
      });
      return scene;
    }
  } // namespace

  bool finished_study_member(const std::filesystem::path &base, const std::string &overrides,
                             const std::filesystem::path &runs, const std::string &name)
  {
    const auto directory = runs / name;
    if (!std::filesystem::is_regular_file(directory / "study_member.json") ||
        !std::filesystem::is_regular_file(directory / "used.prm"))
      return false;
    // A member that stopped (an instability, a run that threw) runs again:
    // the build that reads it back may be one that runs it through.
    const auto record = nlohmann::json::parse(rundir::read_text_file(directory / "study_member.json"));
    if (!record.value("failure", std::string()).empty())
      return false;
    const auto scene = write_member_scene(base, overrides, runs, name);
    // The parameters, not the comments: the header names the scene file's
    // path, which differs for a member gathered from another directory.
    const auto parameters = [](const std::string &prm) {
      std::istringstream in(prm);
      std::string        line, kept;
      while (std::getline(in, line))
        if (line.find_first_not_of(' ') == std::string::npos || line[line.find_first_not_of(' ')] != '#')
          kept += line + '\n';
      return kept;
    };
    return parameters(rundir::read_text_file(directory / "used.prm")) ==
           parameters(pipeline::Scene::load(scene.string(), pipeline::scene_overrides()).used_prm());
  }

  StudyMember run_study_member(const std::filesystem::path &base, const std::string &overrides,
                               const std::filesystem::path &runs, const std::string &name,
                               const pipeline::Mutation *mutation)
  {
    StudyMember member;
    member.name        = name;
    member.directory   = runs / name;
    // A member run again leaves no record of its earlier run behind until
    // it has finished (a stopped run is not read back as finished).
    std::filesystem::remove(member.directory / "study_member.json");
    const auto scene   = write_member_scene(base, overrides, runs, name);
    std::ostringstream quiet;
    pipeline::SceneRun run = pipeline::begin_scene_run(scene.string(), runs, quiet);
    run.mutation           = mutation;
    try
      {
        pipeline::run_sample_stage(run);
        const auto start = std::chrono::steady_clock::now();
        pipeline::run_dem_stage(run);
        member.dem_wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        member.pass    = pipeline::run_compare_stage(run.directory.root(), quiet, mutation);
        member.summary = nlohmann::json::parse(rundir::read_text_file(run.directory.path("summary.json")));
        // A comparison that could not be completed is a stopped member: its
        // summary has no fit to read.
        if (member.summary.contains("analysis") && !member.summary.at("analysis").value("completed", true))
          member.failure = "the comparison could not be completed: " +
                           member.summary.at("analysis").value("reason", std::string());
      }
    catch (const rundir::InputError &)
      {
        throw; // a study's own scene is wrong: not data
      }
    catch (const dem::NumericalInstability &error)
      {
        member.failure     = error.what();
        member.instability = true;
      }
    catch (const std::exception &error)
      {
        member.failure = error.what();
      }
    // The member's record, for a study whose members ran on other ranks
    // (study_ranks.h): what the run itself cannot say afterwards.
    std::filesystem::create_directories(member.directory);
    rundir::write_file_atomically(member.directory / "study_member.json", [&](std::ostream &o) {
      o << nlohmann::json{{"pass", member.pass},
                          {"dem_wall_s", member.dem_wall_s},
                          {"failure", member.failure},
                          {"instability", member.instability}}
             .dump(2)
        << '\n';
    });
    return member;
  }

  StudyMember read_study_member(const std::filesystem::path &runs, const std::string &name)
  {
    StudyMember member;
    member.name      = name;
    member.directory = runs / name;
    const auto record = nlohmann::json::parse(rundir::read_text_file(member.directory / "study_member.json"));
    member.pass        = record.at("pass").get<bool>();
    member.dem_wall_s  = record.at("dem_wall_s").get<double>();
    member.failure     = record.at("failure").get<std::string>();
    member.instability = record.at("instability").get<bool>();
    if (std::filesystem::exists(member.directory / "summary.json"))
      member.summary = nlohmann::json::parse(rundir::read_text_file(member.directory / "summary.json"));
    return member;
  }

  SizeTrend size_trend(const std::vector<double> &sizes, const std::vector<double> &values, const double target)
  {
    SizeTrend t;
    std::vector<double> x, y;
    for (std::size_t k = 0; k < sizes.size(); ++k)
      if (std::isfinite(values[k]))
        {
          x.push_back(std::log10(sizes[k]));
          y.push_back(values[k]);
        }
    t.points = x.size();
    if (x.size() < 3 || *std::min_element(x.begin(), x.end()) == *std::max_element(x.begin(), x.end()))
      return t;
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    t.intercept       = c0;
    t.per_decade      = c1;
    // gsl_fit_linear estimates cov11 from the residuals (n - 2 degrees of
    // freedom): Student's t, as every other 95% interval of the studies.
    const double half = gsl_cdf_tdist_Pinv(0.975, double(x.size() - 2)) * std::sqrt(cov11);
    t.per_decade_low  = c1 - half;
    t.per_decade_high = c1 + half;
    if (t.per_decade_low > 0.0)
      t.size_at_target = std::pow(10.0, (target - c0) / c1);
    return t;
  }

  double radius_error_over_strain(const StudyMember &member)
  {
    if (!member.summary.contains("radius"))
      return NAN;
    const auto  &radius = member.summary.at("radius");
    const double strain = radius.at("predicted_strain").get<double>();
    return strain != 0.0 ? radius.at("max_relative_error").get<double>() / std::abs(strain) : NAN;
  }

  std::string failed_checks(const StudyMember &m, const std::string &separator)
  {
    if (!m.failure.empty())
      return "stopped: " + m.failure;
    std::string names;
    if (m.summary.contains("checks"))
      for (const auto &c : m.summary.at("checks"))
        if (!c.at("pass").get<bool>() && !c.value("advisory", false) && c.value("applicable", true))
          names += (names.empty() ? "" : separator) + c.at("name").get<std::string>();
    return names;
  }

  double modulus_error(const StudyMember &member)
  {
    if (!member.summary.contains("fit"))
      return NAN;
    const auto &fit = member.summary.at("fit");
    return std::abs(fit.at("E").get<double>() / fit.at("E_independent").get<double>() - 1.0);
  }

  std::string study_number(const double value)
  {
    return reports::format_number(value, 3);
  }

  std::string log_log_chart_svg(const std::map<std::string, std::string> &lines,
                                const std::string &xlabel, const std::string &ylabel,
                                const std::string &id)
  {
    reports::GnuplotChart chart;
    std::string  plot;
    int          index = 0;
    for (const auto &[title, data] : lines)
      {
        if (data.empty())
          continue;
        const std::string file = "line" + std::to_string(index++) + ".dat";
        chart.data[file]       = data;
        plot += (plot.empty() ? "plot " : ", ") + reports::gnuplot_quote(file) +
                " using 1:2 with linespoints title " + reports::gnuplot_quote(title);
      }
    chart.script = "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset xlabel " +
                   reports::gnuplot_quote(xlabel) + "\nset ylabel " + reports::gnuplot_quote(ylabel) +
                   "\nset key outside below\nset grid\n" + plot + "\n";
    return reports::svg_for_html(reports::render_chart_svg(chart), id);
  }
} // namespace swellcheck::studies
