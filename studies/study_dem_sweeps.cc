#include "studies/study_dem_sweeps.h"

#include "compare/elastic_moduli.h"

#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "reports/html_page.h"
#include "pipeline/pipeline.h"
#include "pipeline/scene.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace swellcheck::studies
{
  namespace
  {
    // The small-swelling loading, to a fixed strain so that every rate sees
    // the same physics: alpha t = 0.006 (small-swelling: 1e-5 x 600).
    constexpr double sweep_strain = 0.006;
    constexpr double sweep_rate   = 1e-5;


    std::string sample_override(const std::filesystem::path &sample, const unsigned particles)
    {
      return "subsection Sample\n  set particles = " + std::to_string(particles) +
             "\n  set directory = " + std::filesystem::absolute(sample).string() + "\nend\n";
    }

    // The loading to alpha t = sweep_strain at `rate`, with 30 snapshots.
    std::string loading_override(const double rate)
    {
      const double end = sweep_strain / std::abs(rate);
      return "subsection Loading\n  set swelling rate = " + rundir::full_precision(rate) +
             "\nend\nsubsection Integration\n  set end time = " + rundir::full_precision(end) +
             "\nend\nsubsection Output\n  set snapshot interval = " + rundir::full_precision(end / 30.0) +
             "\nend\n";
    }

    // The deviation R_dem/R0 - R_pred/R0 at each snapshot before `until`.
    rundir::CsvTable radius_table(const StudyMember &m)
    {
      return rundir::CsvTable::read(m.directory / "compare" / "radius.csv");
    }

    std::vector<double> radius_deviation(const rundir::CsvTable &t, const double until)
    {
      std::vector<double> d;
      for (std::size_t r = 0; r < t.rows(); ++r)
        if (t.number(r, "t") < until)
          d.push_back(t.number(r, "R_over_R0_dem") - t.number(r, "R_over_R0_prediction"));
      return d;
    }

    double initiation_time(const StudyMember &m)
    {
      if (m.summary.contains("crack") && m.summary["crack"].contains("initiation_time") &&
          m.summary["crack"]["initiation_time"].is_number())
        return m.summary["crack"]["initiation_time"].get<double>();
      return INFINITY;
    }

    // alpha, R0 / c (c = sqrt(E / rho_2D) with the sample's own E and its
    // areal density) and |alpha| R0 / c of a member that ran.
    void set_transit(SweepPoint &p)
    {
      const StudyMember &m = p.member;
      if (!m.summary.contains("fit") || !m.summary.contains("sample"))
        return;
      const dem::Parameters used =
        pipeline::Scene::load((m.directory / "used.prm").string()).dem_parameters();
      const double areal = used.sample.density * m.summary["sample"]["solid_fraction"].get<double>();
      const double E     = m.summary["fit"]["E_independent"].get<double>();
      p.transit_time     = m.summary["sample"]["R0"].get<double>() / compare::wave_speed(E, areal);
      p.swelling_rate    = used.loading.swelling_rate;
      p.rate_transit_product = std::abs(p.swelling_rate) * p.transit_time;
    }

    SweepPoint point(const std::string &sweep, const double value, const unsigned particles,
                     StudyMember member, std::ostream &log)
    {
      SweepPoint p;
      p.sweep     = sweep;
      p.value     = value;
      p.particles = particles;
      p.member    = std::move(member);
      if (p.member.failure.empty())
        {
          p.E_error      = modulus_error(p.member);
          p.R_error      = radius_error_over_strain(p.member);
          set_transit(p);
        }
      log << "  " << sweep << " "
          << (sweep == "sample size" ? std::to_string(particles) : study_number(value)) << " ("
          << particles << " disks): "
          << (p.member.failure.empty()
                ? "E error " + study_number(p.E_error) + ", R error " + study_number(p.R_error) + ", dem " +
                    study_number(p.member.dem_wall_s) + " s, checks " + (p.member.pass ? "pass" : "FAIL")
                : "stopped: " + p.member.failure)
          << '\n';
      return p;
    }

    // Errors of `p` against the reference member.
    void set_self_errors(SweepPoint &p, const StudyMember &reference)
    {
      if (!p.member.failure.empty() || !reference.failure.empty())
        return;
      const double E     = p.member.summary["fit"]["E"].get<double>();
      const double E_ref = reference.summary["fit"]["E"].get<double>();
      p.E_self_error     = std::abs(E / E_ref - 1.0);
      const double until = std::min(initiation_time(p.member), initiation_time(reference));
      const rundir::CsvTable reference_table = radius_table(reference);
      const auto     d      = radius_deviation(radius_table(p.member), until);
      const auto     d_ref  = radius_deviation(reference_table, until);
      const double   strain =
        reference_table.number(reference_table.rows() - 1, "R_over_R0_prediction") - 1.0;
      double       largest = 0.0;
      for (std::size_t k = 0; k < std::min(d.size(), d_ref.size()); ++k)
        largest = std::max(largest, std::abs(d[k] - d_ref[k]));
      p.R_self_error = largest / std::abs(strain);
    }
  } // namespace

  std::filesystem::path study_sample(const std::filesystem::path &dir, const unsigned particles,
                                     std::ostream &log)
  {
    const auto samples = dir / "samples";
    const auto scene   = samples / (std::to_string(particles) + ".prm");
    rundir::write_file_atomically(scene, [&](std::ostream &o) {
      o << "subsection Sample\n  set particles = " << particles << "\nend\n";
    });
    std::ostringstream quiet;
    const pipeline::SceneRun     run = pipeline::begin_scene_run(scene.string(), samples, quiet);
    if (!std::filesystem::exists(run.directory.path("sample/sample.json")))
      {
        log << "  sample of " << particles << " disks ...\n";
        pipeline::run_sample_stage(run); // the embedded sample for 1133, else prepared
      }
    return run.directory.path("sample");
  }

  std::vector<SweepPoint> time_step_sweep(const std::filesystem::path &dir, const unsigned particles,
                                          const std::vector<double> &fractions, std::ostream &log)
  {
    const auto sample = study_sample(dir, particles, log);
    const auto base   = dir / "dem-base.prm";
    write_study_base(base, "paper-swelling",
                     "subsection Output\n  set write vtu = false\nend\n" +
                       sample_override(sample, particles) + loading_override(sweep_rate));
    const auto   runs    = dir / "runs";
    const double finest  = *std::min_element(fractions.begin(), fractions.end()) / 2.0;
    const auto   step_of = [&](const double f) {
      return "subsection Integration\n  set time step fraction = " + rundir::full_precision(f) + "\nend\n";
    };
    StudyMember reference = run_study_member(base, step_of(finest), runs, "time-step-reference");
    log << "  time step reference " << study_number(finest) << ": dem " << study_number(reference.dem_wall_s)
        << " s\n";
    std::vector<SweepPoint> points;
    for (const double f : fractions)
      {
        points.push_back(point("time step", f, particles,
                               run_study_member(base, step_of(f), runs, "time-step-" + study_number(f)), log));
        set_self_errors(points.back(), reference);
      }
    return points;
  }

  std::vector<SweepPoint> swelling_rate_sweep(const std::filesystem::path &dir, const unsigned particles,
                                              const std::vector<double> &rates, std::ostream &log)
  {
    const auto sample = study_sample(dir, particles, log);
    const auto base   = dir / ("rate-base-" + std::to_string(particles) + ".prm");
    write_study_base(base, "paper-swelling",
                     "subsection Output\n  set write vtu = false\nend\n" +
                       sample_override(sample, particles));
    std::vector<SweepPoint> points;
    for (const double rate : rates)
      points.push_back(point("swelling rate", rate, particles,
                             run_study_member(base, loading_override(rate), dir / "runs",
                                              "rate-" + std::to_string(particles) + "-" + study_number(rate)),
                             log));
    return points;
  }

  std::vector<SweepPoint> sample_size_sweep(const std::filesystem::path &dir,
                                            const std::vector<unsigned> &sizes, std::ostream &log)
  {
    const auto base = dir / "size-base.prm";
    write_study_base(base, "paper-swelling", "subsection Output\n  set write vtu = false\nend\n");
    std::vector<SweepPoint> points;
    for (const unsigned n : sizes)
      {
        std::filesystem::path sample;
        try
          {
            sample = study_sample(dir, n, log);
          }
        catch (const rundir::InputError &)
          {
            throw; // the study's own scene is wrong: not data
          }
        catch (const std::exception &error)
          {
            // A sample that cannot be prepared (a stage over its step
            // budget) is a point of the sweep that stopped, not the end of
            // the study.
            StudyMember failed;
            failed.name    = "size-" + std::to_string(n);
            failed.failure = std::string("sample preparation: ") + error.what();
            points.push_back(point("sample size", n, n, failed, log));
            continue;
          }
        points.push_back(point("sample size", n, n,
                               run_study_member(base, sample_override(sample, n), dir / "runs",
                                                "size-" + std::to_string(n)),
                               log));
      }
    return points;
  }

  void write_sweep_csv(std::ostream &out, const std::vector<SweepPoint> &points)
  {
    rundir::CsvWriter csv(out, {"sweep", "value", "particles", "E_error", "R_error_over_strain",
                        "E_error_vs_reference", "R_error_vs_reference", "dem_wall_s",
                        "transit_time", "checks_pass", "stopped", "alpha_R0_over_c",
                        "failed_checks"}); // failed_checks: names separated by spaces
    for (const auto &p : points)
      csv.row({p.sweep, p.value, p.particles, p.E_error, p.R_error, p.E_self_error, p.R_self_error,
               p.member.dem_wall_s, p.transit_time, p.member.pass, p.member.failure,
               p.rate_transit_product, p.member.failure.empty() ? failed_checks(p.member, " ") : ""});
  }
} // namespace swellcheck::studies
