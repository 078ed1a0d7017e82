// `swellcheck study work-precision`, the continuum part: the error of
// sigma_rr and R at the final time against wall time and right-hand-side
// evaluations, for ARKode explicit, ARKode implicit and IDA across
// tolerances, and for meshes at a tight tolerance. Written to
// DIR/study/work-precision/ (continuum.csv, index.html).
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "rundir/run_directory.h"
#include "pipeline/scene.h"
#include "studies/studies.h"
#include "studies/study_dem_sweeps.h"

#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"
#include "continuum/reference_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace swellcheck::studies
{
  namespace
  {
    struct Setting
    {
      std::string                      method; ///< one line of the chart
      continuum::Parameters            parameters;
    };

    struct Outcome
    {
      std::string method, setting;
      double      tolerance = 0.0;
      unsigned    cells = 0, degree = 0;
      double      sigma_rr_error = 0.0, radius_error = 0.0, wall_s = 0.0;
      long        rhs = 0;
      std::string failure; ///< empty if it ran
    };
  } // namespace

  int run_work_precision_study(const std::filesystem::path &out, std::ostream &log,
                                const std::vector<unsigned> &sizes)
  {
    // The paper's swelling scene at alpha t = 0.5: far enough into the
    // finite-strain regime that time integration, not only the mesh, counts.
    continuum::Parameters base = pipeline::Scene::load("paper-swelling").continuum_parameters();
    base.youngs_modulus        = 1.0;
    base.end_time              = 0.5 / base.swelling_rate;
    base.cost_study            = false;
    const std::vector<double> times = {base.end_time};
    log << "study work-precision: continuum at alpha t = 0.5 (reference: Chebyshev rate-exact, "
           "rtol 1e-12)\n";
    const continuum::RateExactSolution reference = continuum::solve_rate_exact(base, times, 1e-12);

    std::vector<Setting> settings;
    const std::pair<continuum::TimeIntegrator, const char *> integrators[] = {
      {continuum::TimeIntegrator::arkode_explicit, "ARKode explicit"},
      {continuum::TimeIntegrator::arkode_implicit, "ARKode implicit"},
      {continuum::TimeIntegrator::ida, "IDA"}};
    for (const auto &[integrator, name] : integrators)
      for (const double tolerance : {1e-4, 1e-6, 1e-8, 1e-10})
        {
          continuum::Parameters p = base;
          p.integrator            = integrator;
          p.relative_tolerance    = tolerance;
          p.element_degree        = 3;
          p.refinements           = 5; // 32 cells: the mesh error stays below 1e-11
          settings.push_back({std::string(name) + " P3 32 cells", p});
        }
    for (const unsigned refinements : {1u, 2u, 3u, 4u})
      for (const unsigned degree : {2u, 3u})
        {
          continuum::Parameters p = base;
          p.integrator            = continuum::TimeIntegrator::arkode_explicit;
          p.relative_tolerance    = 1e-10;
          p.element_degree        = degree;
          p.refinements           = refinements;
          settings.push_back({"mesh sweep P" + std::to_string(degree) + " (ARKode explicit rtol 1e-10)", p});
        }

    std::vector<Outcome> outcomes;
    for (std::size_t k = 0; k < settings.size(); ++k)
      {
        const auto &s = settings[k];
        Outcome     o;
        o.method    = s.method;
        o.tolerance = s.parameters.relative_tolerance;
        o.degree    = s.parameters.element_degree;
        o.cells     = 1u << s.parameters.refinements;
        try
          {
            const auto fe     = continuum::solve_radial_fe(s.parameters, times);
            const auto errors = continuum::compare_to_reference(fe.snapshots.back(),
                                                                reference.snapshots.back());
            o.setting        = fe.statistics.setting;
            o.sigma_rr_error = errors.sigma_rr_max_relative;
            o.radius_error   = errors.radius_relative;
            o.wall_s         = fe.statistics.wall_seconds;
            o.rhs            = fe.statistics.rhs_evaluations;
          }
        catch (const std::exception &error)
          {
            o.failure = error.what(); // a failed setting is data, not a crash
          }
        log << "  [" << k + 1 << "/" << settings.size() << "] " << s.method << ", rtol "
            << o.tolerance << ", " << o.cells << " cells: "
            << (o.failure.empty() ? "error " + study_number(o.sigma_rr_error) + ", " +
                                      study_number(1e3 * o.wall_s) + " ms, " + std::to_string(o.rhs) +
                                      " RHS"
                                  : "failed: " + o.failure)
            << '\n';
        outcomes.push_back(o);
      }

    const rundir::RunDirectory study(out / "study", "work-precision");
    study.write("continuum.csv", [&](std::ostream &csv_out) {
      rundir::CsvWriter csv(csv_out, {"method", "rtol", "degree", "cells", "sigma_rr_error", "R_error",
                              "wall_s", "rhs_evaluations", "failed"});
      for (const auto &o : outcomes)
        csv.row({o.method, o.tolerance, o.degree, o.cells, o.sigma_rr_error, o.radius_error,
                 o.wall_s, static_cast<long>(o.rhs), !o.failure.empty()});
    });

    // Two charts, log-log, one line per method: the error of sigma_rr (at
    // quadrature points; the mesh bounds it) and of R (superconvergent at the
    // outer node, so the time integration shows) against wall time.
    const auto chart_of = [&](const bool radius) {
      std::map<std::string, std::string> lines;
      for (const auto &o : outcomes)
        {
          const double error = radius ? o.radius_error : o.sigma_rr_error;
          if (o.failure.empty() && error > 0.0)
            lines[o.method] += study_number(o.wall_s) + " " + study_number(error) + "\n";
        }
      return log_log_chart_svg(lines, "wall time (s)",
                               radius ? "relative error of R at the final time"
                                      : "max relative error of sigma_{rr} at the final time",
                               radius ? "wpR" : "wps");
    };
    const std::string sigma_chart = chart_of(false), radius_chart = chart_of(true);

    // The conclusions, from the data: the cheapest setting below a target.
    const auto cheapest = [&](const bool radius, const double target) {
      const Outcome *best = nullptr;
      for (const auto &o : outcomes)
        if (o.failure.empty() && (radius ? o.radius_error : o.sigma_rr_error) <= target &&
            (!best || o.wall_s < best->wall_s))
          best = &o;
      const std::string what = std::string(radius ? "R" : "sigma_rr") + " error of " + study_number(target);
      if (!best)
        return "No setting reached a relative " + what + ".";
      return "The cheapest setting reaching a relative " + what + " at alpha t = 0.5 is " +
             best->method + " at rtol " + study_number(best->tolerance) + " (" +
             std::to_string(best->cells) + " cells P" + std::to_string(best->degree) + "): " +
             study_number(1e3 * best->wall_s) + " ms, " + std::to_string(best->rhs) +
             " right-hand-side evaluations.";
    };
    const std::string conclusion = cheapest(false, 1e-6) + " " + cheapest(true, 1e-10);
    std::vector<std::vector<std::string>> rows;
    for (const auto &o : outcomes)
      rows.push_back({reports::html_escape(o.method), study_number(o.tolerance), std::to_string(o.cells),
                      std::to_string(o.degree),
                      o.failure.empty() ? study_number(o.sigma_rr_error) : "failed: " + reports::html_escape(o.failure),
                      study_number(o.radius_error), study_number(1e3 * o.wall_s), std::to_string(o.rhs)});
    const std::string continuum_section =
      "<h2>Continuum: the finite-element solve</h2>"
      "<p>Errors at the final time (alpha t = 0.5, the paper's swelling scene, E = 1) against "
      "the Chebyshev reference, against wall time; one line per method. " +
      reports::html_escape(conclusion) + "</p><h3>sigma_rr</h3><figure>" + sigma_chart +
      "<figcaption>" + reports::html_escape(cheapest(false, 1e-6)) + " The mesh bounds sigma_rr: the "
      "tolerance sweeps on 32 cells flatten at the spatial error.</figcaption></figure><h3>R</h3>"
      "<figure>" + radius_chart + "<figcaption>" + reports::html_escape(cheapest(true, 1e-10)) +
      " R (the outer node) shows the time integration.</figcaption></figure>" +
      reports::html_table({"method", "rtol", "cells", "P", "sigma_rr error", "R error", "wall (ms)", "RHS"}, rows);
    log << "study work-precision: " << conclusion << '\n';

    const DemWorkPrecision dem = dem_work_precision(out / "study" / "work-precision", sizes, log);
    study.write("dem.csv", [&](std::ostream &o) { write_sweep_csv(o, dem.points); });
    study.write("dem_vs_quasi_static.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"alpha", "E_difference", "R_difference", "first_break_load_difference",
                                "dynamic_wall_s", "quasi_static_wall_s"});
      for (const auto &d : dem.against_quasi_static)
        csv.row({d.alpha, d.E, d.R, d.first_break, d.wall_s, dem.quasi_static_wall_s});
    });
    const std::string body = "<h1>Work-precision: accuracy against cost</h1>" + continuum_section +
                             dem.section;
    study.write_text("index.html", reports::html_page("swellcheck study: work-precision", body));
    log << "study work-precision: " << dem.conclusion << "\n  wrote "
        << study.path("index.html").string() << '\n';
    return rundir::exit_status::success;
  }
} // namespace swellcheck::studies
