// `swellcheck study ensemble`: independent samples (seeds) of several sizes for
// the strength ratio, the force ratio and the fitted E, with mean and 95%
// interval, and how they depend on the sample size (the size effect on the
// tensile strength). Each member is a full run (prepare, dem, compare) of
// the paper's swelling scene with another seed and size, in
// DIR/study/ensemble/runs/; the table and page in DIR/study/ensemble/.
#include "compare/paper_numbers.h"
#include "compare/reproduction.h"
#include "rundir/check_json.h"
#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "reports/scene_report.h"
#include "pipeline/pipeline.h"
#include "rundir/run_directory.h"
#include "studies/studies.h"
#include "studies/study_ranks.h"
#include "studies/study_runs.h"

#include <nlohmann/json.hpp>

#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <map>
#include <tuple>
#include <ostream>

namespace swellcheck::studies
{
  namespace
  {
    struct Member
    {
      unsigned particles = 0, seed = 0;
      double   ratio = NAN, force_ratio = NAN, force_ratio_sample = NAN, E = NAN, E_independent = NAN;
      bool     pass = false;
      std::vector<compare::Claim> claims; ///< the member's own reproduction table
    };

    struct Statistic
    {
      double mean = NAN, low = NAN, high = NAN;
    };

    std::string trend_sentence(const std::string &quantity, const SizeTrend &t, const double target)
    {
      if (!std::isfinite(t.per_decade))
        return "The " + quantity + "'s trend needs three values over two sizes at least.";
      std::string text = "A fit of the " + quantity + " against log10 N over the " + std::to_string(t.points) +
                         " samples: " + study_number(t.per_decade) + " per decade of N [" +
                         study_number(t.per_decade_low) + ", " + study_number(t.per_decade_high) + "]";
      if (std::isfinite(t.size_at_target))
        text += "; if it held, the paper's " + study_number(target) + " would be reached at N = " +
                study_number(t.size_at_target) + " disks (an extrapolation; a saturating trend would reach it later or never).";
      else if (t.per_decade_low <= 0.0 && t.per_decade_high >= 0.0)
        text += ": no significant trend at these sizes.";
      else
        text += ": it falls with N.";
      return text;
    }

    // Mean and Student-t 95% interval of independent samples.
    Statistic statistic(const std::vector<double> &values)
    {
      Statistic s;
      if (values.empty())
        return s;
      s.mean                 = gsl_stats_mean(values.data(), 1, values.size());
      std::tie(s.low, s.high) = compare::mean_interval(s.mean, values);
      return s;
    }
  } // namespace

  int run_ensemble_study(const std::filesystem::path &out, std::ostream &log,
                         const std::vector<unsigned> &sizes, const std::vector<unsigned> &seeds,
                         const bool resume)
  {
    const auto                  runs  = out / "study" / "ensemble" / "runs";
    std::vector<Member>         members;
    log << "study ensemble: " << sizes.size() * seeds.size()
        << " samples (prepare, dem, compare each; the paper's swelling scene)\n";
    const auto base = out / "study" / "ensemble" / "base.prm";
    write_study_base(base, "paper-swelling", "subsection Output\n  set write vtu = false\nend\n");
    // Each rank runs its share of the members (study_ranks.h); rank 0 then
    // reads them all back, in order, and writes the study.
    const StudyRanks ranks = study_ranks();
    if (ranks.size > 1 && ranks.is_root())
      log << "study ensemble: members over " << ranks.size << " MPI ranks (member k on rank k mod "
          << ranks.size << ")\n";
    const auto member_name = [](const unsigned particles, const unsigned seed) {
      return "swelling-" + std::to_string(particles) + "-seed-" + std::to_string(seed);
    };
    std::exception_ptr stopped; // why this rank could not run its share
    try
      {
        std::size_t index = 0;
        for (const unsigned particles : sizes)
          for (const unsigned seed : seeds)
            if (ranks.runs(index++))
              {
                // The paper's swelling scene with another sample (prepared by
                // the sample stage; none is embedded for these).
                const std::string overrides = "subsection Sample\n  set particles = " + std::to_string(particles) +
                                              "\n  set seed = " + std::to_string(seed) + "\nend\n";
                const std::string name = member_name(particles, seed);
                if (resume && finished_study_member(base, overrides, runs, name))
                  log << "  " << name << ": finished earlier for the same parameters; read back (--resume)\n";
                else
                  run_study_member(base, overrides, runs, name);
              }
      }
    catch (const std::exception &)
      {
        stopped = std::current_exception();
      }
    const bool every_rank_ran = all_ranks(!stopped);
    wait_for_every_rank();
    if (stopped)
      std::rethrow_exception(stopped);
    if (!ranks.is_root())
      return rundir::exit_status::success;
    if (!every_rank_ran)
      throw std::runtime_error("study ensemble: another rank stopped (its message is in its output)");
    std::size_t index = 0;
    for (const unsigned particles : sizes)
      for (const unsigned seed : seeds)
        {
          ++index;
          Member m;
          m.particles = particles;
          m.seed      = seed;
          const std::string name = member_name(particles, seed);
          const StudyMember run = read_study_member(runs, name);
          if (!run.failure.empty())
            throw std::runtime_error("study ensemble: " + name + ": " + run.failure);
          m.pass = run.pass;
          const auto &summary = run.summary;
          if (summary.contains("strength"))
            {
              m.ratio       = summary["strength"]["ratio"].get<double>();
              m.force_ratio = summary["strength"]["force_ratio"].get<double>();
              m.force_ratio_sample = summary["strength"].value("force_ratio_sample", NAN);
            }
          m.claims        = rundir::claims_from_json(summary, (runs / name / "summary.json").string());
          m.E             = summary["fit"]["E"].get<double>();
          m.E_independent = summary["fit"]["E_independent"].get<double>();
          members.push_back(m);
          log << "  [" << index << "/" << sizes.size() * seeds.size() << "] " << particles
              << " disks, seed " << seed << ": strength ratio " << study_number(m.ratio)
              << ", force ratio " << study_number(m.force_ratio) << " (failure zone; sample " << study_number(m.force_ratio_sample) << "), E " << study_number(m.E) << " (own "
              << study_number(m.E_independent) << "), checks " << (m.pass ? "pass" : "FAIL") << '\n';
        }

    const rundir::RunDirectory study(out / "study", "ensemble");
    study.write("ensemble.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"particles", "seed", "strength_ratio", "force_ratio", "force_ratio_sample",
                                "E", "E_independent", "checks_pass"});
      for (const auto &m : members)
        csv.row({m.particles, m.seed, m.ratio, m.force_ratio, m.force_ratio_sample, m.E, m.E_independent,
                 m.pass});
    });

    // The reproduction table of each size with the ensemble's intervals:
    // each claim's mean over the seeds and its Student-t 95% interval.
    std::map<unsigned, std::vector<compare::Claim>> reproduction;
    for (const unsigned particles : sizes)
      {
        std::vector<std::string>                   order;
        std::map<std::string, std::vector<double>> values;
        std::map<std::string, double>              paper;
        for (const auto &m : members)
          if (m.particles == particles)
            for (const auto &c : m.claims)
              {
                if (!paper.count(c.claim))
                  order.push_back(c.claim), paper[c.claim] = c.paper;
                if (std::isfinite(c.value))
                  values[c.claim].push_back(c.value);
              }
        for (const auto &claim : order)
          {
            const Statistic   st = statistic(values[claim]);
            const std::size_t n  = values[claim].size();
            reproduction[particles].push_back(compare::make_claim(
              claim, paper[claim], st.mean, st.low, st.high,
              "mean and Student-t 95% interval over " + std::to_string(n) + " independent samples of " +
                std::to_string(particles) + " disks (seeds)",
              n < 2 ? "fewer than two samples gave a value: no interval"
                    : "The scatter between samples, not within one run; each member's own table and "
                      "reasons are in runs/*/summary.json."));
          }
      }
    nlohmann::json reproduction_json = nlohmann::json::object();
    for (const auto &[particles, claims] : reproduction)
      reproduction_json[std::to_string(particles)] = rundir::claims_to_json(claims);
    study.write_text("reproduction.json", reproduction_json.dump(2) + "\n");

    // Statistics per size.
    struct SizeStatistics
    {
      Statistic ratio, force_ratio, E_over_independent;
    };
    std::map<unsigned, SizeStatistics> by_size;
    for (const unsigned particles : sizes)
      {
        std::vector<double> ratio, force, E;
        for (const auto &m : members)
          if (m.particles == particles)
            {
              if (std::isfinite(m.ratio))
                ratio.push_back(m.ratio), force.push_back(m.force_ratio);
              E.push_back(m.E / m.E_independent);
            }
        by_size[particles] = {statistic(ratio), statistic(force), statistic(E)};
      }

    reports::GnuplotChart chart;
    std::string  ratio_data, force_data;
    for (const auto &[particles, s] : by_size)
      {
        ratio_data += std::to_string(particles) + " " + study_number(s.ratio.mean) + " " +
                      study_number(s.ratio.low) + " " + study_number(s.ratio.high) + "\n";
        force_data += std::to_string(particles) + " " + study_number(s.force_ratio.mean) + " " +
                      study_number(s.force_ratio.low) + " " + study_number(s.force_ratio.high) + "\n";
      }
    chart.data["ratio.dat"] = ratio_data;
    chart.data["force.dat"] = force_data;
    const double smallest = by_size.empty() ? 100.0 : by_size.begin()->first;
    const double largest  = by_size.empty() ? 10000.0 : by_size.rbegin()->first;
    const std::string paper_strength = study_number(compare::paper::strength_ratio);
    const std::string paper_force    = study_number(compare::paper::force_ratio);
    chart.script = "set logscale x\nset xrange [" + study_number(smallest / 1.5) + ":" +
                   study_number(largest * 1.5) + "]\nset yrange [0:*]\nset grid\n"
                   "set xlabel 'number of disks'\nset ylabel 'ratio (dimensionless)'\n"
                   "set key outside below\n"
                   "plot 'ratio.dat' using 1:2:3:4 with yerrorlines title 'sigma_th / sigma_y (mean, 95%)', "
                   "'force.dat' using 1:2:3:4 with yerrorlines title 'strongest / mean tensile force of the failure zone', " +
                   paper_strength + " with lines dt 2 title 'paper: " + paper_strength + "', " + paper_force +
                   " with lines dt 3 title 'paper: " + paper_force + "'\n";
    const std::string svg = reports::svg_for_html(reports::render_chart_svg(chart), "en");

    std::string conclusion;
    for (const auto &[particles, s] : by_size)
      conclusion += std::to_string(particles) + " disks: strength ratio " + study_number(s.ratio.mean) +
                    " [" + study_number(s.ratio.low) + ", " + study_number(s.ratio.high) + "], force ratio " +
                    study_number(s.force_ratio.mean) + " [" + study_number(s.force_ratio.low) + ", " +
                    study_number(s.force_ratio.high) + "], E / E_independent " +
                    study_number(s.E_over_independent.mean) + " [" + study_number(s.E_over_independent.low) +
                    ", " + study_number(s.E_over_independent.high) + "]. ";
    // The size effect in one sentence, from the smallest and largest size.
    std::string size_effect = "One size only: no size effect measured.";
    if (by_size.size() >= 2)
      {
        const auto &[n0, s0] = *by_size.begin();
        const auto &[n1, s1] = *by_size.rbegin();
        const auto  trend    = [](const double a, const double b) {
          return std::string(b > a ? "rises" : "falls") + " from " + reports::format_number(a, 3) + " to " +
                 reports::format_number(b, 3);
        };
        size_effect = "From " + std::to_string(n0) + " to " + std::to_string(n1) +
                      " disks the strength ratio sigma_th / sigma_y " + trend(s0.ratio.mean, s1.ratio.mean) +
                      " and the force ratio " + trend(s0.force_ratio.mean, s1.force_ratio.mean) +
                      ": the measured tensile strength depends on the sample size, as the strongest "
                      "force's excess over the mean does (paper at 1133 disks: " +
                      study_number(compare::paper::strength_ratio) + " and " +
                      study_number(compare::paper::force_ratio) + ").";
      }
    // The trend with the size, from every member.
    std::vector<double> member_sizes, member_ratios, member_forces;
    for (const auto &m : members)
      {
        member_sizes.push_back(double(m.particles));
        member_ratios.push_back(m.ratio);
        member_forces.push_back(m.force_ratio);
      }
    const SizeTrend ratio_trend = size_trend(member_sizes, member_ratios, compare::paper::strength_ratio);
    const SizeTrend force_trend = size_trend(member_sizes, member_forces, compare::paper::force_ratio);
    const std::string trend_text = trend_sentence("strength ratio", ratio_trend, compare::paper::strength_ratio) +
                                   " " + trend_sentence("force ratio", force_trend, compare::paper::force_ratio);
    // Does it saturate? The change of the mean between the two largest
    // sizes, with the two 95% half-widths in quadrature.
    std::string saturation;
    if (by_size.size() >= 3)
      {
        const auto last = std::prev(by_size.end()), before = std::prev(last);
        const Statistic &a = before->second.ratio, &b = last->second.ratio;
        const double change = b.mean - a.mean;
        const double half = std::hypot(0.5 * (a.high - a.low), 0.5 * (b.high - b.low));
        const double decades = std::log10(double(last->first) / double(before->first));
        saturation = "From " + std::to_string(before->first) + " to " + std::to_string(last->first) +
                     " disks the mean strength ratio changes by " + study_number(change) + " [" +
                     study_number(change - half) + ", " + study_number(change + half) + "] (" +
                     study_number(change / decades) + " per decade): " +
                     (change - half > 0.0 ? "it still rises." :
                                            "no significant rise at the largest sizes, so the logarithmic fit "
                                            "over all sizes overstates the trend there (it may saturate below "
                                            "the paper's " + study_number(compare::paper::strength_ratio) + ").");
      }
    size_effect += " " + trend_text + (saturation.empty() ? "" : " " + saturation);
    const auto trend_json = [](const SizeTrend &t) {
      return nlohmann::json{{"intercept", t.intercept},
                            {"per_decade", t.per_decade},
                            {"per_decade_ci95", {t.per_decade_low, t.per_decade_high}},
                            {"size_at_paper_value", t.size_at_target},
                            {"samples", t.points}};
    };
    study.write_text("trend.json", nlohmann::json{{"model", "value = intercept + per_decade log10(N)"},
                                                  {"strength_ratio", trend_json(ratio_trend)},
                                                  {"force_ratio", trend_json(force_trend)}}
                                       .dump(2) +
                                     "\n");
    std::vector<std::vector<std::string>> rows;
    for (const auto &m : members)
      rows.push_back({std::to_string(m.particles), std::to_string(m.seed), study_number(m.ratio),
                      study_number(m.force_ratio), study_number(m.force_ratio_sample), study_number(m.E),
                      study_number(m.E_independent),
                      m.pass ? "pass" : "FAIL"});
    std::string reproduction_html;
    for (const auto &[particles, claims] : reproduction)
      reproduction_html += "<h2>The paper's numbers at " + std::to_string(particles) +
                           " disks, with the ensemble's intervals</h2>" +
                           reports::reproduction_table_html(reproduction_json[std::to_string(particles)]);
    const std::string body =
      "<h1>Ensemble: independent samples and the size effect</h1><p>The paper's swelling scene on " +
      std::to_string(seeds.size()) +
      " samples (seeds) of each size; mean and Student-t 95% interval. " + reports::html_escape(conclusion) +
      "</p><figure>" + svg + "<figcaption>" + reports::html_escape(size_effect) +
      "</figcaption></figure>" +
      reports::html_table({"disks", "seed", "sigma_th/sigma_y", "force ratio (failure zone)",
                           "force ratio (sample)", "E (fit)", "E (own)", "checks"},
                 rows) +
      reproduction_html;
    study.write_text("index.html", reports::html_page("swellcheck study: ensemble", body));
    log << "study ensemble: " << conclusion << "\nstudy ensemble: " << trend_text
        << (saturation.empty() ? "" : " " + saturation) << "\n  wrote " << study.path("index.html").string() << '\n';
    return rundir::exit_status::success;
  }
} // namespace swellcheck::studies
