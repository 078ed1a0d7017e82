// The report stage: reads a finished run (summary.json and the tables of
// DIR/SCENE/), draws the figures and writes DIR/SCENE/report/index.html.
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "reports/particle_pictures.h"
#include "pipeline/pipeline.h"
#include "rundir/json_file.h"
#include "reports/report_inputs.h"
#include "reports/scene_report.h"
#include "reports/lesson_page.h"
#include "reports/stress_charts.h"
#include "rundir/version.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

namespace swellcheck::pipeline
{
  namespace
  {
    nlohmann::json read_summary(const std::filesystem::path &scene_directory)
    {
      const auto path = scene_directory / "summary.json";
      if (!std::filesystem::is_regular_file(path))
        throw rundir::InputError(path.string() + ": missing; the report needs a compared run "
                                         "(run `swellcheck compare " +
                         scene_directory.string() + "` first)");
      return rundir::read_json_file(path);
    }

    double independent_modulus(const nlohmann::json &summary, const std::filesystem::path &path)
    {
      const auto fit = summary.find("fit");
      if (fit == summary.end() || !fit->is_object() || !fit->contains("E_independent") ||
          !fit->at("E_independent").is_number())
        throw rundir::InputError(path.string() + ": no fit.E_independent (the continuum curves are "
                                         "drawn at it)");
      return fit->at("E_independent").get<double>();
    }

    double first_break_time(const nlohmann::json &summary)
    {
      const auto crack = summary.find("crack");
      if (crack != summary.end() && crack->is_object() && crack->contains("initiation_time") &&
          crack->at("initiation_time").is_number())
        return crack->at("initiation_time").get<double>();
      return std::numeric_limits<double>::infinity();
    }
  } // namespace

  namespace
  {
    // The disks within `radius` of the swelling disk `particle` (its id), with
    // the contacts among them.
    reports::SnapshotPicture around_disk(const reports::SnapshotPicture &last, const std::uint64_t particle,
                                const double radius, const std::string &where)
    {
      const auto found = std::find_if(last.disks.begin(), last.disks.end(),
                                      [&](const reports::Disk &d) { return d.id == particle; });
      if (found == last.disks.end())
        throw rundir::InputError(where + ": the swelling particle " + std::to_string(particle) +
                         " is not in the final snapshot");
      const double cx = found->x, cy = found->y;
      const auto   inside = [&](const double x, const double y) {
        return std::hypot(x - cx, y - cy) <= radius;
      };
      reports::SnapshotPicture out;
      out.time = last.time;
      for (const auto &d : last.disks)
        if (inside(d.x, d.y))
          out.disks.push_back(d);
      for (const auto &c : last.contacts)
        if (inside(c.x0, c.y0) && inside(c.x1, c.y1))
          out.contacts.push_back(c);
      return out;
    }

    // Another engine's run beside swellcheck's (engines.json), for any
    // scene: its table and checks, and where both runs have them both
    // engines' R(t) and sigma_max(t) and swellcheck's crack pattern. A
    // figure whose tables a run lacks is left out, not the page.
    void add_engines(reports::SceneReport &report, const std::filesystem::path &scene_directory)
    {
      if (!std::filesystem::is_regular_file(scene_directory / "engines.json"))
        return;
      report.engines = rundir::read_json_file(scene_directory / "engines.json");
      const auto reference = scene_directory / report.engines.value("reference_run", "");
      const auto has = [&](const std::string &file) {
        return std::filesystem::is_regular_file(reference / file) &&
               std::filesystem::is_regular_file(scene_directory / file);
      };
      const auto series = [&](const std::string &file, const std::string &column) {
        std::vector<reports::EngineSeries> both;
        for (const auto &[dir, k] : {std::pair{reference, 0}, std::pair{scene_directory, 1}})
          {
            const rundir::CsvTable table = rundir::CsvTable::read(dir / file);
            table.require_columns({"t", column});
            reports::EngineSeries one;
            one.engine = report.engines["engines"][k].value("engine", "");
            for (std::size_t row = 0; row < table.rows(); ++row)
              {
                one.t.push_back(table.number(row, "t"));
                one.values.push_back(table.number(row, column));
              }
            both.push_back(std::move(one));
          }
        return both;
      };
      if (report.engines.contains("engines") && report.engines["engines"].is_array() &&
          report.engines["engines"].size() == 2)
        {
          if (has("compare/radius.csv"))
            report.figures.engines_radius_svg = reports::render_chart_svg(
              reports::engines_chart(series("compare/radius.csv", "R_over_R0_dem"), "R(t) / R_0"));
          if (has("compare/stress_growth.csv"))
            report.figures.engines_sigma_svg = reports::render_chart_svg(reports::engines_chart(
              series("compare/stress_growth.csv", "sigma_max_dem"), "σ_{max}(t) (E_n = 1)"));
          if (has("dem/snapshots.csv") && has("dem/breaks.csv"))
            {
              const auto reference_index = reports::read_snapshot_index(reference);
              if (!reference_index.empty())
                report.figures.engines_reference_crack_svg = reports::crack_picture_svg(
                  reports::read_snapshot_picture(reference_index.back()), reports::read_broken_bonds(reference));
            }
        }
    }

    // The uniform and single-particle scenes, and a gradient scene whose
    // comparison could not be completed: the sample, the final forces.
    void write_field_report(reports::SceneReport &report, const std::filesystem::path &scene_directory)
    {
      const auto            index = reports::read_snapshot_index(scene_directory);
      const reports::SnapshotPicture first = reports::read_snapshot_picture(index.front());
      report.figures.sample_time  = first.time;
      report.figures.sample_svg   = reports::sample_picture_svg(first);
      reports::SnapshotPicture final_state = reports::read_snapshot_picture(index.back());
      if (report.summary.value("field", "") == "single-particle")
        {
          const auto summary_file = (scene_directory / "summary.json").string();
          if (!report.summary.contains("swelling_particle") ||
              !report.summary["swelling_particle"].is_number_unsigned())
            throw rundir::InputError(summary_file +
                             ": key 'swelling_particle' missing or not a particle id (an integer >= 0); "
                             "expected the single-particle run's swelling particle (written by "
                             "`swellcheck compare`: run it again)");
          final_state = around_disk(final_state, report.summary["swelling_particle"].get<std::uint64_t>(),
                                    7.0, summary_file + " against " + index.back().particles.string());
        }
      report.figures.forces_time          = final_state.time;
      report.figures.largest_normal_force = reports::largest_normal_force(final_state);
      report.figures.forces_svg           = reports::normal_force_picture_svg(final_state);
      const rundir::RunDirectory run(scene_directory.parent_path(), report.scene);
      run.write_text("report/index.html", reports::scene_report_html(report));
    }

    /// The disks and contacts the report's snapshot slider holds in all
    /// (about 35 bytes each in the page): every snapshot of the paper's
    /// samples (41 of 3600), about 12 of a 20000-disk run's, three of a
    /// 100000-disk run's (whose 41 made a 430 MB page that took 3.5 GB to
    /// write).
    constexpr std::size_t report_slider_element_budget = 1'000'000;
  } // namespace

  void run_report_stage(const std::filesystem::path &given_directory)
  {
    // DIR/SCENE/ and ./ have a name only once made absolute and normal.
    std::filesystem::path scene_directory = std::filesystem::absolute(given_directory).lexically_normal();
    if (scene_directory.filename().empty())
      scene_directory = scene_directory.parent_path();
    reports::SceneReport report;
    report.scene    = scene_directory.filename().string();
    report.summary  = read_summary(scene_directory);
    report.used_prm = rundir::read_text_file(scene_directory / "used.prm");
    report.version  = rundir::version_text();
    add_engines(report, scene_directory);
    report.over_time.push_back(reports::read_lesson_run(
      scene_directory, "run", "The force network at each snapshot; the last is the final state.",
      report_slider_element_budget));
    if (report.summary.value("field", "gradient") == "gradient" &&
        std::filesystem::is_regular_file(scene_directory / "continuum/profiles.csv"))
      {
        const auto fit = report.summary.find("fit");
        if (fit != report.summary.end() && fit->is_object() && fit->contains("E_independent") &&
            fit->at("E_independent").is_number())
          reports::add_continuum_profiles(report.over_time.back(), scene_directory,
                                          fit->at("E_independent").get<double>());
      }
    if (report.summary.value("field", "gradient") != "gradient" ||
        !reports::comparison_completed(report.summary))
      return write_field_report(report, scene_directory);
    const double E_independent = independent_modulus(report.summary, scene_directory / "summary.json");
    const double first_break   = first_break_time(report.summary);

    reports::SceneFigures &figures = report.figures;
    const auto    index   = reports::read_snapshot_index(scene_directory);
    // A snapshot the slider holds (it keeps the final state and the last
    // before the first break, and the first unless a large sample's budget
    // spares it) is not read again; another is read into `read`.
    std::optional<reports::SnapshotPicture> read;
    const auto picture = [&](const reports::SnapshotEntry &entry) -> const reports::SnapshotPicture & {
      const reports::LessonRun &slider = report.over_time.back();
      const std::size_t         row    = std::size_t(&entry - index.data());
      for (std::size_t k = 0; k < slider.snapshot_numbers.size(); ++k)
        if (slider.snapshot_numbers[k] == row)
          return slider.snapshots[k];
      read = reports::read_snapshot_picture(entry);
      return *read;
    };
    {
      const reports::SnapshotPicture &first = picture(index.front());
      figures.sample_time         = first.time;
      figures.sample_svg          = reports::sample_picture_svg(first);
    }
    {
      const reports::SnapshotPicture &before = picture(last_snapshot_before(index, first_break));
      figures.forces_time          = before.time;
      figures.largest_normal_force = reports::largest_normal_force(before);
      figures.forces_svg           = reports::normal_force_picture_svg(before);
    }
    {
      const reports::SnapshotPicture &final_state = picture(index.back());
      figures.crack_time                = final_state.time;
      figures.crack_svg = reports::crack_picture_svg(final_state, reports::read_broken_bonds(scene_directory));
    }

    const rundir::CsvTable stress_growth = rundir::CsvTable::read(scene_directory / "compare/stress_growth.csv");
    {
      const reports::ProfileChart profiles =
        reports::stress_profile_chart(rundir::CsvTable::read(scene_directory / "compare/profiles.csv"),
                             rundir::CsvTable::read(scene_directory / "compare/models.csv"),
                             stress_growth, E_independent);
      figures.profiles_continuum_time = profiles.continuum_time;
      if (profiles.fit_times > 0)
        figures.profiles_svg = reports::render_chart_svg(profiles.chart);
    }
    figures.radius_svg =
      reports::render_chart_svg(reports::radius_chart(rundir::CsvTable::read(scene_directory / "compare/radius.csv"), first_break));
    {
      const reports::GrowthChart growth  = reports::stress_growth_chart(stress_growth, E_independent);
      figures.growth_slope      = growth.slope;
      figures.growth_intercept  = growth.intercept;
      figures.growth_r_squared  = growth.r_squared;
      figures.growth_svg        = reports::render_chart_svg(growth.chart);
    }

    const std::string html = reports::scene_report_html(report);
    const rundir::RunDirectory run(scene_directory.parent_path(), report.scene);
    run.write_text("report/index.html", html);
  }
} // namespace swellcheck::pipeline
