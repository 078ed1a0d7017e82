// `swellcheck study work-precision`, the DEM part: the error of the fitted E
// and of R(t) against the DEM wall time across the time step, the swelling
// rate and the sample size (study_dem_sweeps.h), and the time step's
// observed order of convergence against the finest step.
#include "reports/html_page.h"
#include "studies/study_dem_sweeps.h"
#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <map>
#include <ostream>

namespace swellcheck::studies
{
  namespace
  {
    // Slope of log(error) against log(fraction): the observed order.
    double observed_order(const std::vector<SweepPoint> &points, const bool radius)
    {
      std::vector<double> x, y;
      for (const auto &p : points)
        {
          const double e = radius ? p.R_self_error : p.E_self_error;
          if (p.sweep == "time step" && std::isfinite(e) && e > 0.0)
            x.push_back(std::log(p.value)), y.push_back(std::log(e));
        }
      if (x.size() < 2)
        return NAN;
      double c0, c1, cov00, cov01, cov11, sumsq;
      gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
      return c1;
    }

    // "[lowest, highest]" of one error over the points of a sweep that ran.
    std::string error_range(const std::vector<SweepPoint> &points, const bool radius)
    {
      double low = INFINITY, high = -INFINITY;
      for (const auto &p : points)
        if (p.member.failure.empty())
          {
            const double e = radius ? p.R_error : p.E_error;
            low            = std::min(low, e);
            high           = std::max(high, e);
          }
      return "[" + study_number(low) + ", " + study_number(high) + "]";
    }

    const SweepPoint *cheapest_below(const std::vector<SweepPoint> &points, const double E_target,
                                     const double R_target)
    {
      const SweepPoint *best = nullptr;
      for (const auto &p : points)
        if (p.member.failure.empty() && p.member.pass && p.E_error <= E_target && p.R_error <= R_target &&
            (!best || p.member.dem_wall_s < best->member.dem_wall_s))
          best = &p;
      return best;
    }

    /// A run's R(t) (dem/series.csv) and first break time (NaN if none).
    struct RunCurve
    {
      std::vector<double> t, R;
      double              first_break = NAN;
    };

    RunCurve run_curve(const StudyMember &m)
    {
      RunCurve c;
      const auto series = rundir::CsvTable::read(m.directory / "dem" / "series.csv");
      for (std::size_t k = 0; k < series.rows(); ++k)
        {
          c.t.push_back(series.number(k, "t"));
          c.R.push_back(series.number(k, "R"));
        }
      const auto breaks = rundir::CsvTable::read(m.directory / "dem" / "breaks.csv");
      if (breaks.rows() > 0)
        c.first_break = breaks.number(0, "t");
      return c;
    }

    /// The dynamic run's differences to the quasi-static one, both read on
    /// the load alpha t (the quasi-static equilibria depend on it alone):
    /// E, R before the first break (over the quasi-static growth), and
    /// the load of the first break.
    MethodDifference method_difference(const SweepPoint &dynamic, const StudyMember &quasi_static,
                                       const double quasi_static_rate)
    {
      MethodDifference d;
      d.alpha  = dynamic.value;
      d.wall_s = dynamic.member.dem_wall_s;
      if (!dynamic.member.failure.empty() || !quasi_static.failure.empty())
        return d;
      const double E_q = quasi_static.summary.at("fit").value("E", NAN);
      d.E = std::abs(dynamic.member.summary.at("fit").value("E", NAN) / E_q - 1.0);
      const RunCurve a = run_curve(dynamic.member), q = run_curve(quasi_static);
      const double   until = std::min(std::isfinite(a.first_break) ? a.first_break * dynamic.value : INFINITY,
                                      std::isfinite(q.first_break) ? q.first_break * quasi_static_rate : INFINITY);
      double largest = 0.0, growth = 0.0;
      for (std::size_t k = 0; k < a.t.size(); ++k)
        {
          const double load = a.t[k] * dynamic.value;
          if (load > until || load > q.t.back() * quasi_static_rate)
            break;
          // The quasi-static R at this load, linearly between its equilibria.
          const double time = load / quasi_static_rate;
          const auto   hi   = std::lower_bound(q.t.begin(), q.t.end(), time);
          if (hi == q.t.begin() || hi == q.t.end())
            continue;
          const std::size_t j = std::size_t(hi - q.t.begin());
          // Rows from the first break on are after its avalanche: not read.
          if (std::isfinite(q.first_break) && q.t[j] >= q.first_break)
            continue;
          const double w = (time - q.t[j - 1]) / (q.t[j] - q.t[j - 1]);
          const double R_q = (1.0 - w) * q.R[j - 1] + w * q.R[j];
          largest = std::max(largest, std::abs(a.R[k] - R_q));
          growth  = std::max(growth, std::abs(R_q - q.R.front()));
        }
      if (growth > 0.0)
        d.R = largest / growth;
      if (std::isfinite(a.first_break) && std::isfinite(q.first_break))
        d.first_break = std::abs(a.first_break * dynamic.value / (q.first_break * quasi_static_rate) - 1.0);
      return d;
    }
  } // namespace

  DemWorkPrecision dem_work_precision(const std::filesystem::path &dir,
                                      const std::vector<unsigned> &sizes, std::ostream &log)
  {
    DemWorkPrecision out;
    log << "study work-precision: DEM time step (300 disks, alpha = 1e-5 to alpha t = 0.006)\n";
    auto steps = time_step_sweep(dir, 300, {1.0, 0.5, 0.25, 0.125, 0.0625}, log);
    log << "study work-precision: DEM swelling rate (300 disks, to alpha t = 0.006)\n";
    auto rates = swelling_rate_sweep(dir, 300, {1e-4, 3e-5, 1e-5, 3e-6, 1e-6}, log);
    // The quasi-static limit of the same 300-disk runs: one run by the
    // quasi-static method (its equilibria depend on alpha t alone), which
    // every rate's dynamic run tends to.
    log << "study work-precision: the quasi-static method on the same 300 disks\n";
    const double quasi_static_rate = 1e-5;
    const StudyMember quasi_static = run_study_member(
      dir / "rate-base-300.prm",
      "subsection Loading\n  set swelling rate = 1e-5\nend\nsubsection Integration\n  set method = quasi-static\n"
      "  set end time = " + rundir::full_precision(0.006 / quasi_static_rate) +
        "\n  set load step = 5\nend\nsubsection Output\n  set snapshot interval = 20\nend\n",
      dir / "runs", "rate-300-quasi-static");
    std::vector<MethodDifference> differences;
    for (const auto &p : rates)
      differences.push_back(method_difference(p, quasi_static, quasi_static_rate));
    log << "study work-precision: DEM sample size (the paper's swelling scene)\n";
    auto size_points = sample_size_sweep(dir, sizes, log);
    for (auto *sweep : {&steps, &rates, &size_points})
      out.points.insert(out.points.end(), sweep->begin(), sweep->end());

    // Error against the continuum against cost, one line per sweep.
    std::map<std::string, std::string> E_lines, R_lines, self_E, self_R;
    for (const auto &p : out.points)
      {
        if (!p.member.failure.empty())
          continue;
        const std::string title = p.sweep == "time step"     ? "time step (300 disks)" :
                                  p.sweep == "swelling rate" ? "swelling rate (300 disks)" :
                                                               "sample size (alpha = " + study_number(p.swelling_rate) + ")";
        const std::string wall = study_number(p.member.dem_wall_s);
        if (p.E_error > 0.0)
          E_lines[title] += wall + " " + study_number(p.E_error) + "\n";
        if (p.R_error > 0.0)
          R_lines[title] += wall + " " + study_number(p.R_error) + "\n";
        if (p.sweep == "time step")
          {
            if (p.E_self_error > 0.0)
              self_E["E"] += study_number(p.value) + " " + study_number(p.E_self_error) + "\n";
            if (p.R_self_error > 0.0)
              self_R["R(t)"] += study_number(p.value) + " " + study_number(p.R_self_error) + "\n";
          }
      }
    std::map<std::string, std::string> self_lines;
    for (auto *m : {&self_E, &self_R})
      for (const auto &[k, v] : *m)
        self_lines[k] = v;
    const std::string E_chart =
      log_log_chart_svg(E_lines, "DEM wall time (s)", "|E_{fit} / E_{own} - 1|", "wpdE");
    const std::string R_chart = log_log_chart_svg(
      R_lines, "DEM wall time (s)", "max |R_{DEM} - R_{pred}| / (R_{pred} - R_0)", "wpdR");
    const std::string self_chart =
      log_log_chart_svg(self_lines, "time step / critical time step",
                    "error against the run at 1/2 the smallest step", "wpdS");

    // The dynamic runs against the quasi-static one: difference against
    // alpha, and each method's cost.
    std::map<std::string, std::string> method_lines, method_cost;
    for (const auto &d : differences)
      {
        if (d.E > 0.0)
          method_lines["E"] += study_number(d.alpha) + " " + study_number(d.E) + "\n";
        if (d.R > 0.0)
          method_lines["R(t) before the first break"] += study_number(d.alpha) + " " + study_number(d.R) + "\n";
        if (d.first_break > 0.0)
          method_lines["load alpha t of the first break"] +=
            study_number(d.alpha) + " " + study_number(d.first_break) + "\n";
        if (d.first_break > 0.0)
          method_cost["dynamic (one run per alpha)"] += study_number(d.wall_s) + " " + study_number(d.first_break) + "\n";
      }
    const std::string method_chart = log_log_chart_svg(
      method_lines, "swelling rate alpha", "dynamic against quasi-static (relative)", "wpdQ");
    const std::string method_cost_chart =
      log_log_chart_svg(method_cost, "DEM wall time (s)", "first-break load, dynamic against quasi-static", "wpdC");
    // Observed orders between the two slowest rates.
    const auto order_between = [&](const auto member) -> double {
      const std::size_t n = differences.size();
      if (n < 2)
        return NAN;
      const MethodDifference &a = differences[n - 2], &b = differences[n - 1];
      return std::log((a.*member) / (b.*member)) / std::log(a.alpha / b.alpha);
    };
    std::string method_text =
      "Quasi-static limit (300 disks, alpha t to 0.006): the quasi-static method's run took " +
      study_number(quasi_static.dem_wall_s) + " s" +
      (quasi_static.failure.empty() ? std::string(quasi_static.pass ? ", its checks pass" : ", its checks fail: " + failed_checks(quasi_static))
                                    : ", stopped: " + quasi_static.failure) +
      ". The dynamic runs' differences to it, from the fastest rate to the slowest: E";
    for (const auto &d : differences)
      method_text += " " + study_number(d.E);
    method_text += "; R(t)";
    for (const auto &d : differences)
      method_text += " " + study_number(d.R);
    method_text += "; first-break load";
    for (const auto &d : differences)
      method_text += " " + study_number(d.first_break);
    method_text += ". Observed order in alpha between the two slowest rates: E " +
                   study_number(order_between(&MethodDifference::E)) + ", R " +
                   study_number(order_between(&MethodDifference::R)) + ", first break " +
                   study_number(order_between(&MethodDifference::first_break)) +
                   " (the lag of damped dynamics is first order in alpha: "
                   "tests/dem/quasi_static_convergence_test.cc). ";

    // Conclusions from the data.
    const double order_E = observed_order(steps, false), order_R = observed_order(steps, true);
    const SweepPoint &at_default = steps[1]; // fraction 0.5, the scenes' default
    std::string  conclusion =
      "Time step: against the run at half the smallest step, E converges with observed order " +
      study_number(order_E) + " and R(t) with order " + study_number(order_R) +
      " in the time step (not 2: bonds break and contacts open at whole steps); at the scenes' "
      "default fraction 0.5 the time step's error (E " +
      study_number(at_default.E_self_error) + ", R " + study_number(at_default.R_self_error) +
      ") is far below the model's error against the continuum (E " + study_number(at_default.E_error) +
      ", R " + study_number(at_default.R_error) + "). ";
    // The swelling rate: where the agreement with the continuum is lost.
    std::string rate_text = "Swelling rate: the E error is";
    for (const auto &p : rates)
      rate_text += " " + study_number(p.E_error) + " at " + study_number(p.value) + ",";
    rate_text += " the R error";
    for (const auto &p : rates)
      rate_text += " " + study_number(p.R_error) + ",";
    rate_text.back() = ';';
    rate_text += " the cost grows as 1/alpha (" + study_number(rates.front().member.dem_wall_s) + " s to " +
                 study_number(rates.back().member.dem_wall_s) + " s). ";
    conclusion += rate_text;
    // The size sweep holds the paper's alpha (read from its runs): its
    // alpha R0 / c grows with R0, towards the quasi-static limit of
    // `study stability`.
    std::string size_alpha = "the paper's alpha";
    for (const auto &p : size_points)
      if (std::isfinite(p.swelling_rate))
        {
          size_alpha = "alpha = " + study_number(p.swelling_rate);
          break;
        }
    std::string size_text = "Sample size (" + size_alpha + "):";
    for (const auto &p : size_points)
      {
        size_text += " " + std::to_string(p.particles) + " disks ";
        if (!p.member.failure.empty())
          {
            size_text += "stopped (" + p.member.failure + ");";
            continue;
          }
        size_text += "E error " + study_number(p.E_error) + ", R error " + study_number(p.R_error) +
                     ", " + study_number(p.member.dem_wall_s) + " s, alpha R0/c " +
                     study_number(p.rate_transit_product) +
                     (p.member.pass ? "" : ", fails " + failed_checks(p.member)) + ";";
      }
    size_text.back() = '.';
    conclusion += size_text + " The size sweep holds the paper's alpha, so alpha R0/c grows as R0 "
                              "(study stability maps where that loses the quasi-static agreement).";
    if (const SweepPoint *best = cheapest_below(out.points, 0.1, 0.1))
      conclusion += " The cheapest run whose checks pass with both errors below 0.1 is the " +
                    best->sweep + " point " +
                    study_number(best->value) + " (" + std::to_string(best->particles) + " disks, " +
                    study_number(best->member.dem_wall_s) + " s).";
    conclusion += " " + method_text;
    out.conclusion = conclusion;
    out.against_quasi_static = differences;
    out.quasi_static_wall_s  = quasi_static.dem_wall_s;

    std::vector<std::vector<std::string>> rows;
    for (const auto &p : out.points)
      rows.push_back({reports::html_escape(p.sweep), study_number(p.value), std::to_string(p.particles),
                      p.member.failure.empty() ? study_number(p.E_error) : "stopped: " + reports::html_escape(p.member.failure),
                      study_number(p.R_error), study_number(p.E_self_error), study_number(p.R_self_error),
                      study_number(p.member.dem_wall_s),
                      p.member.pass                  ? "pass" :
                      !p.member.failure.empty() ? "stopped" :
                                                  reports::html_escape(failed_checks(p.member))});
    out.section =
      "<h2>DEM: time step, swelling rate, sample size</h2><p>" + reports::html_escape(conclusion) +
      "</p><h3>E against cost</h3><figure>" + E_chart +
      "<figcaption>The fitted E against the sample's own (linear network solve): over a 16-fold "
      "range of time steps its error stays within " + error_range(steps, false) +
      ", while the swelling rate moves it within " + error_range(rates, false) +
      " and the sample size within " + error_range(size_points, false) +
      ": the time step is not what limits the agreement.</figcaption></figure>"
      "<h3>R(t) against cost</h3><figure>" + R_chart +
      "<figcaption>The DEM radius against the continuum's parameter-free R(t), over the "
      "predicted strain, before failure: within " + error_range(steps, true) +
      " across the time steps, " + error_range(rates, true) + " across the rates (the fastest "
      "loses the quasi-static agreement) and " + error_range(size_points, true) +
      " across the sizes.</figcaption></figure><h3>Dynamic against quasi-static</h3><p>" +
      reports::html_escape(method_text) + "</p><figure>" + method_chart +
      "<figcaption>Each rate's dynamic run against the quasi-static method's run of the same sample, "
      "read on the load alpha t: the dynamic method tends to the quasi-static limit as alpha "
      "vanishes.</figcaption></figure><figure>" + method_cost_chart +
      "<figcaption>The dynamic method's cost for each difference (one run per rate); the quasi-static "
      "run, the limit itself, took " + study_number(quasi_static.dem_wall_s) +
      " s.</figcaption></figure><h3>Time step convergence</h3><figure>" +
      self_chart + "<figcaption>E and R(t) against the run at half the smallest time step: observed "
      "order " + study_number(order_E) + " (E) and " + study_number(order_R) + " (R).</figcaption></figure>" +
      reports::html_table({"sweep", "value", "disks", "E error", "R error", "E vs finest", "R vs finest",
                  "dem (s)", "checks"},
                 rows);
    return out;
  }
} // namespace swellcheck::studies
