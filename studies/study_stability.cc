// `swellcheck study stability`: where the methods fail and how the failure
// is detected.
//   - DEM: time step / critical time step against the damping ratio, on a
//     bonded 300-disk lattice under gradient swelling: every run either
//     completes or stops with dem::NumericalInstability (never a result).
//   - DEM: the swelling rate against the sample's elastic wave transit
//     time, on 300 and 1133 disks (study_dem_sweeps.h): where the
//     quasi-static agreement with the continuum is lost, detected by the
//     scene's checks.
//   - Continuum: each integrator asked to go towards and past the
//     finite-time blow-up of R(t) on swelling: it completes, or stops with
//     the time and the reason.
// Written to DIR/study/stability/ (dem_time_step.csv, swelling_rate.csv,
// continuum_blowup.csv, index.html).
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "rundir/run_directory.h"
#include "pipeline/scene.h"
#include "studies/studies.h"
#include "studies/study_dem_sweeps.h"

#include "continuum/radial_fe_solver.h"
#include "dem/lattice_sample.h"
#include "dem/numerical_instability.h"
#include "dem/simulation.h"

#include <algorithm>
#include <map>
#include <ostream>

namespace swellcheck::studies
{
  namespace
  {
    struct DemOutcome
    {
      double      fraction = 0.0, damping = 0.0;
      bool        stable   = true;
      std::string detected; ///< how the instability was detected, or "completed"
    };

    struct ContinuumOutcome
    {
      std::string integrator;
      double      alpha_t = 0.0;
      bool        completed = true;
      double      radius_ratio = 0.0; ///< R / R0 at the end, if completed
      std::string message;
    };


    struct RateMap
    {
      std::vector<SweepPoint> points;
      std::string             chart, conclusion;
    };

    // The swelling rate against the elastic wave transit time R0 / c.
    RateMap swelling_rate_map(const std::filesystem::path &dir, std::ostream &log)
    {
      RateMap map;
      log << "study stability: swelling rate against the wave transit time (to alpha t = 0.006)\n";
      for (const auto &[particles, rates] :
           std::vector<std::pair<unsigned, std::vector<double>>>{
             {300, {1e-4, 3e-5, 1e-5, 3e-6, 1e-6}}, {1133, {1e-4, 3e-5, 1e-5, 3e-6}}})
        {
          auto points = swelling_rate_sweep(dir, particles, rates, log);
          map.points.insert(map.points.end(), points.begin(), points.end());
        }
      reports::GnuplotChart chart;
      std::map<unsigned, std::string> R_lines, E_lines;
      std::string                     failed;
      for (const auto &p : map.points)
        {
          if (!p.member.failure.empty())
            continue;
          const std::string x = study_number(p.rate_transit_product);
          R_lines[p.particles] += x + " " + study_number(p.R_error) + "\n";
          E_lines[p.particles] += x + " " + study_number(p.E_error) + "\n";
          if (!p.member.pass)
            failed += x + " " + study_number(std::max(p.R_error, p.E_error)) + "\n";
        }
      std::string plot;
      for (const auto &[particles, data] : R_lines)
        {
          const std::string n = std::to_string(particles);
          chart.data["R" + n + ".dat"] = data;
          chart.data["E" + n + ".dat"] = E_lines[particles];
          plot += (plot.empty() ? "plot " : ", ") + reports::gnuplot_quote("R" + n + ".dat") +
                  " using 1:2 with linespoints title " + reports::gnuplot_quote("R(t) error, " + n + " disks") +
                  ", " + reports::gnuplot_quote("E" + n + ".dat") + " using 1:2 with linespoints dt 2 title " +
                  reports::gnuplot_quote("E error, " + n + " disks");
        }
      chart.data["failed.dat"] = failed.empty() ? "nan nan\n" : failed;
      plot += ", 'failed.dat' using 1:2 with points pt 2 ps 2.5 lc rgb '#d62728' title 'a check failed'";
      chart.script = "set logscale xy\nset format y '10^{%L}'\n"
                     "set xlabel 'alpha R_0 / c (swelling rate x elastic wave transit time)'\n"
                     "set ylabel 'error against the continuum'\nset grid\nset key outside below\n" +
                     plot + "\n";
      // Per size: the largest alpha T with every check passing, the smallest
      // with one failing, and which.
      std::string conclusion = "Quasi-static agreement by sample size:";
      for (const unsigned particles : {300u, 1133u})
        {
          double            passing = 0.0;
          const SweepPoint *failing = nullptr;
          for (const auto &p : map.points)
            {
              if (p.particles != particles)
                continue;
              const double aT = p.rate_transit_product;
              if (p.member.pass)
                passing = std::max(passing, aT);
              else if (!failing || aT < failing->rate_transit_product)
                failing = &p;
            }
          conclusion += " " + std::to_string(particles) + " disks pass up to alpha R0/c = " +
                        study_number(passing) +
                        (failing ? ", fail from " + study_number(failing->rate_transit_product) +
                                     " (alpha = " + study_number(failing->value) + ": " +
                                     failed_checks(failing->member) + ")"
                                 : ", never fail") +
                        ";";
        }
      conclusion.back() = '.';
      map.conclusion = conclusion;
      map.chart      = "<figure>" + reports::svg_for_html(reports::render_chart_svg(chart), "sr") + "<figcaption>" +
                  reports::html_escape(conclusion) + "</figcaption></figure>";
      return map;
    }
  } // namespace

  int run_stability_study(const std::filesystem::path &out, std::ostream &log)
  {
    // --- DEM: time step against damping.
    dem::Parameters base = pipeline::Scene::load("small-swelling").dem_parameters();
    base.integration.allow_unstable_time_step = true;
    base.integration.end_condition            = dem::EndCondition::end_time;
    base.integration.snapshot_times.clear();
    base.loading.swelling_rate = 1e-4;
    const dem::Sample lattice  = dem::make_bonded_triangular_lattice(base.sample);
    std::vector<DemOutcome> dem_outcomes;
    const std::vector<double> fractions = {0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0};
    const std::vector<double> dampings  = {0.0, 0.05, 0.1, 0.3, 0.7};
    log << "study stability: DEM time step against damping (" << lattice.particles.size()
        << "-disk bonded lattice, " << fractions.size() * dampings.size() << " runs)\n";
    for (const double damping : dampings)
      for (const double fraction : fractions)
        {
          dem::Parameters p                = base;
          p.contact.damping_ratio          = damping;
          p.integration.time_step_fraction = fraction;
          DemOutcome o{fraction, damping, true, "completed"};
          try
            {
              dem::Simulation simulation(lattice, p);
              // 3000 steps: an unstable mode grows by orders of magnitude
              // well before that.
              p.integration.end_time = 3000 * simulation.time_step();
              dem::Simulation run(lattice, p);
              run.run();
            }
          catch (const dem::NumericalInstability &error)
            {
              o.stable   = false;
              o.detected = error.what();
            }
          dem_outcomes.push_back(o);
          log << "  damping " << damping << ", fraction " << fraction << ": "
              << (o.stable ? "stable" : "unstable") << '\n';
        }

    // --- Continuum: towards and past the blow-up of R(t).
    continuum::Parameters c = pipeline::Scene::load("paper-swelling").continuum_parameters();
    c.youngs_modulus        = 1.0;
    c.cost_study            = false;
    c.element_degree        = 3;
    c.refinements           = 3;
    std::vector<ContinuumOutcome> continuum_outcomes;
    const std::pair<continuum::TimeIntegrator, const char *> integrators[] = {
      {continuum::TimeIntegrator::arkode_explicit, "ARKode explicit"},
      {continuum::TimeIntegrator::arkode_implicit, "ARKode implicit"},
      {continuum::TimeIntegrator::ida, "IDA"}};
    log << "study stability: continuum integrators towards the blow-up of R(t)\n";
    for (const auto &[integrator, name] : integrators)
      for (const double alpha_t : {1.0, 1.3, 1.4, 1.42, 1.45, 1.5})
        {
          continuum::Parameters p = c;
          p.integrator            = integrator;
          p.relative_tolerance    = 1e-8;
          p.end_time              = alpha_t / p.swelling_rate;
          ContinuumOutcome o{name, alpha_t, true, 0.0, ""};
          try
            {
              const auto fe  = continuum::solve_radial_fe(p, {p.end_time});
              o.radius_ratio = fe.snapshots.back().R / p.initial_radius;
            }
          catch (const std::exception &error)
            {
              o.completed = false;
              o.message   = error.what();
            }
          continuum_outcomes.push_back(o);
          log << "  " << name << ", alpha t = " << alpha_t << ": "
              << (o.completed ? "R/R0 = " + study_number(o.radius_ratio) : "stopped") << '\n';
        }

    const rundir::RunDirectory study(out / "study", "stability");
    study.write("dem_time_step.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"damping_ratio", "time_step_fraction", "stable", "detected"});
      for (const auto &d : dem_outcomes)
        csv.row({d.damping, d.fraction, d.stable,
                 d.stable ? std::string("completed")
                          : std::string(d.detected.find("finite") != std::string::npos
                                          ? "non-finite state"
                                          : "energy growth")});
    });
    study.write("continuum_blowup.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"integrator", "alpha_t", "completed", "R_over_R0"});
      for (const auto &d : continuum_outcomes)
        csv.row({d.integrator, d.alpha_t, d.completed, d.radius_ratio});
    });

    // The DEM map: stable (0) or not (1), one point per run.
    reports::GnuplotChart chart;
    std::string  stable_points, unstable_points;
    for (const auto &d : dem_outcomes)
      (d.stable ? stable_points : unstable_points) += study_number(d.fraction) + " " + study_number(d.damping) + "\n";
    chart.data["stable.dat"]   = stable_points.empty() ? "nan nan\n" : stable_points;
    chart.data["unstable.dat"] = unstable_points.empty() ? "nan nan\n" : unstable_points;
    chart.script = "set xlabel 'time step / critical time step (dem/time_step.h)'\n"
                   "set ylabel 'contact damping ratio'\nset grid\nset key outside below\n"
                   "set xrange [0:6.5]\nset yrange [-0.05:0.75]\n"
                   "plot 'stable.dat' using 1:2 with points pt 7 ps 1.5 lc rgb '#1f77b4' title "
                   "'completed', 'unstable.dat' using 1:2 with points pt 2 ps 2 lc rgb '#d62728' "
                   "title 'stopped: instability detected'\n";
    const std::string dem_chart = reports::svg_for_html(reports::render_chart_svg(chart), "st");

    // The conclusions from the data.
    std::map<double, double> largest_stable, smallest_unstable;
    for (const auto &d : dem_outcomes)
      {
        if (d.stable)
          largest_stable[d.damping] = std::max(largest_stable[d.damping], d.fraction);
        else if (!smallest_unstable.count(d.damping) || d.fraction < smallest_unstable[d.damping])
          smallest_unstable[d.damping] = d.fraction;
      }
    bool bound_holds = true; // every run at a fraction <= 1 completed
    for (const auto &d : dem_outcomes)
      bound_holds = bound_holds && (d.fraction > 1.0 || d.stable);
    std::string dem_conclusion =
      std::string(bound_holds ? "Every time step up to the critical one is stable at every damping ratio "
                                "(the critical step is a bound); "
                              : "A time step at or below the critical one was UNSTABLE: the bound fails; ") +
      "largest stable fraction by damping ratio:";
    for (const auto &[damping, fraction] : largest_stable)
      dem_conclusion += " " + study_number(damping) + ": " + study_number(fraction) +
                        (smallest_unstable.count(damping)
                           ? " (first unstable " + study_number(smallest_unstable[damping]) + ")"
                           : "") + ";";
    dem_conclusion += " every unstable run was stopped with NumericalInstability, none returned results.";
    double first_stop = 0.0, last_completed = 0.0;
    for (const auto &d : continuum_outcomes)
      {
        if (!d.completed && (first_stop == 0.0 || d.alpha_t < first_stop))
          first_stop = d.alpha_t;
        if (d.completed)
          last_completed = std::max(last_completed, d.alpha_t);
      }
    const std::string continuum_conclusion =
      first_stop > 0.0 ? "The integrators complete up to alpha t = " + study_number(last_completed) +
                           " and stop with a message naming the time and the reason from alpha t = " +
                           study_number(first_stop) +
                           " on: the rate-exact R(t) blows up near alpha t = 1.43, before the "
                           "paper's 1.5, and none returns a number past it."
                       : "No integrator stopped up to alpha t = 1.5.";

    const RateMap rate_map = swelling_rate_map(out / "study" / "stability", log);
    study.write("swelling_rate.csv", [&](std::ostream &o) { write_sweep_csv(o, rate_map.points); });
    std::vector<std::vector<std::string>> rate_rows;
    for (const auto &p : rate_map.points)
      rate_rows.push_back({std::to_string(p.particles), study_number(p.value), study_number(p.transit_time),
                           study_number(p.rate_transit_product), study_number(p.E_error),
                           study_number(p.R_error), p.member.pass ? "pass" : reports::html_escape(failed_checks(p.member))});

    std::vector<std::vector<std::string>> dem_rows, continuum_rows;
    for (const auto &d : dem_outcomes)
      dem_rows.push_back({study_number(d.damping), study_number(d.fraction), d.stable ? "completed" : "stopped",
                          reports::html_escape(d.stable ? "" : d.detected)});
    for (const auto &d : continuum_outcomes)
      continuum_rows.push_back({reports::html_escape(d.integrator), study_number(d.alpha_t),
                                d.completed ? "R/R0 = " + study_number(d.radius_ratio)
                                            : "stopped: " + reports::html_escape(d.message)});
    const std::string body =
      "<h1>Stability: where the methods fail</h1>"
      "<h2>DEM: time step against damping</h2><p>Bonded 300-disk lattice, gradient swelling, "
      "3000 steps per run, Integration/allow unstable time step set. " +
      reports::html_escape(dem_conclusion) + "</p><figure>" + dem_chart + "<figcaption>" +
      reports::html_escape(dem_conclusion) + "</figcaption></figure>" +
      reports::html_table({"damping", "fraction", "outcome", "how it was detected"}, dem_rows) +
      "<h2>Continuum: integrators towards the blow-up of R(t)</h2><p>" +
      reports::html_escape(continuum_conclusion) + "</p>" +
      reports::html_table({"integrator", "alpha t", "outcome"}, continuum_rows) +
      "<h2>DEM: swelling rate against the wave transit time</h2><p>The paper's swelling scene to "
      "alpha t = 0.006 at several rates on 300 and 1133 disks; c = sqrt(E / (phi rho)) with the "
      "sample's own E. " + reports::html_escape(rate_map.conclusion) + "</p>" + rate_map.chart +
      reports::html_table({"disks", "alpha", "R0/c", "alpha R0/c", "E error", "R error", "checks"}, rate_rows);
    study.write_text("index.html", reports::html_page("swellcheck study: stability", body));
    log << "study stability: " << dem_conclusion << "\nstudy stability: " << continuum_conclusion
        << "\nstudy stability: " << rate_map.conclusion << "\n  wrote "
        << study.path("index.html").string() << '\n';
    return rundir::exit_status::success;
  }
} // namespace swellcheck::studies
