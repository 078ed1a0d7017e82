#include "pipeline/lesson.h"

#include "pipeline/pipeline.h"
#include "reports/html_page.h"
#include "reports/lesson_page.h"
#include "reports/report_inputs.h"
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"
#include "rundir/run_directory.h"
#include "rundir/version.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace swellcheck::pipeline
{
  namespace
  {
    // The lesson's scenes: 300 disks (the small-swelling sample), a few
    // seconds each, with snapshots close enough for a slider.
    struct LessonScene
    {
      std::string name, prm;
    };

    const std::string small_sample = "subsection Sample\n  set particles = 300\nend\n";

    const std::vector<LessonScene> lesson_scenes = {
      {"lesson-one-particle",
       small_sample + "subsection Loading\n  set swelling field = single-particle\n  set swelling rate = 1e-4\nend\n"
                      "subsection Integration\n  set end condition = end time\n  set end time = 20\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 20\nend\n"
                      "subsection Output\n  set snapshot interval = 2\nend\n"},
      {"lesson-homothety",
       small_sample + "subsection Loading\n  set swelling field = uniform\n  set swelling rate = 1e-5\nend\n"
                      "subsection Integration\n  set end condition = end time\n  set end time = 300\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
                      "subsection Output\n  set snapshot interval = 30\nend\n"},
      {"lesson-gradient",
       small_sample + "subsection Loading\n  set swelling rate = 1e-5\nend\n"
                      "subsection Integration\n  set end time = 600\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
                      "subsection Output\n  set snapshot interval = 20\nend\n"},
    };

    reports::LessonRun read_lesson_run(const std::filesystem::path &dir, const std::string &id,
                                       const std::string &caption)
    {
      reports::LessonRun run;
      run.id      = id;
      run.caption = caption;
      for (const auto &entry : reports::read_snapshot_index(dir))
        run.snapshots.push_back(reports::read_snapshot_picture(entry));
      const double           R0 = rundir::read_json_file(dir / "sample/sample.json").at("R0").get<double>();
      const rundir::CsvTable index = rundir::CsvTable::read(dir / "dem/snapshots.csv");
      index.require_columns({"t", "R"});
      for (std::size_t r = 0; r < index.rows(); ++r)
        {
          run.radius_t.push_back(index.number(r, "t"));
          run.radius_over_R0.push_back(index.number(r, "R") / R0);
        }
      return run;
    }

    /// A check of a run's summary.json: its value and note, as an answer quotes them.
    std::string check_answer(const nlohmann::json &summary, const std::string &name)
    {
      for (const auto &check : summary.value("checks", nlohmann::json::array()))
        if (check.value("name", "") == name)
          return "<code>" + reports::html_escape(name) + "</code> = " +
                 reports::format_number(check.value("value", 0.0)) + " (" +
                 (check.value("pass", false) ? "pass" : "FAIL") + "): " +
                 reports::html_escape(check.value("note", ""));
      return "<code>" + reports::html_escape(name) + "</code>: not in this run's summary";
    }
  } // namespace

  int run_lesson(const std::filesystem::path &out, std::ostream &log)
  {
    rundir::require_writable_directory(out, "--out");
    const std::filesystem::path lesson = out / "lesson";
    std::vector<std::string>    scene_files;
    for (const auto &scene : lesson_scenes)
      {
        rundir::write_file_atomically(lesson / "scenes" / (scene.name + ".prm"),
                                      [&](std::ostream &o) { o << scene.prm; });
        scene_files.push_back((lesson / "scenes" / (scene.name + ".prm")).string());
      }
    VerifyOptions options;
    options.write_index = true;
    const int status = run_verify(scene_files, lesson / "runs", log, options);
    if (status == rundir::exit_status::bad_input || status == rundir::exit_status::not_built_yet)
      return status;
    const auto runs = lesson / "runs";
    const auto summary_of = [&](const std::string &name) { return rundir::read_json_file(runs / name / "summary.json"); };

    std::vector<reports::LessonStep> steps;
    {
      const nlohmann::json summary = summary_of("lesson-one-particle");
      reports::LessonStep  step;
      step.id    = "one-particle";
      step.title = "One particle swells";
      step.text  = "<p>One disk near the centre grows by a rate of 1e-4 per unit time; its neighbours do not. "
                   "It pushes them away: its own bonds are compressed. The ring of bonds around it is "
                   "stretched, as a hoop is when something inside it grows (the paper's Fig. 2).</p>";
      step.runs.push_back(read_lesson_run(runs / "lesson-one-particle", "one-particle-run",
                                          "The whole sample; the forces are around the swelling disk."));
      step.questions.push_back(
        {"Predict: are the ring (orthoradial) bonds around the swelling disk in compression or in tension?",
         "Tension. From this run: " + check_answer(summary, "single_particle.ring_mean_force_over_radial") +
           " And " + check_answer(summary, "single_particle.radial_bonds_with_expected_sign")});
      steps.push_back(std::move(step));
    }
    {
      const nlohmann::json summary = summary_of("lesson-homothety");
      reports::LessonStep  step;
      step.id    = "homothety";
      step.title = "Every particle swells alike";
      step.text  = "<p>Every disk grows at the same rate: the sample grows as a photograph enlarges (a homothety). "
                   "Two touching disks that both grow move apart by exactly their growth, so no contact "
                   "deforms: no self-stress, only the small forces that carry the growth at a finite rate.</p>";
      step.runs.push_back(read_lesson_run(runs / "lesson-homothety", "homothety-run",
                                          "R(t) grows like exp(alpha t); the forces stay far below the bonds' strength."));
      step.questions.push_back(
        {"Predict: how large do the bond forces get, compared with the bonds' strength f<sub>n</sub><sup>y</sup>?",
         "Tiny. From this run: " + check_answer(summary, "uniform.max_force_over_yield")});
      steps.push_back(std::move(step));
    }
    {
      const nlohmann::json summary = summary_of("lesson-gradient");
      reports::LessonStep  step;
      step.id    = "gradient";
      step.title = "A radial gradient of swelling: self-stresses, then a crack";
      step.text  = "<p>Now the rate grows with the distance from the centre, alpha r/R<sub>0</sub>: the outside "
                   "grows faster than the inside and stretches it. The inside ends in tension all round, the "
                   "outside in compression along its circumference, with no load on the boundary at all: "
                   "self-stresses. When the tension reaches the bonds' strength, a crack starts.</p>";
      step.runs.push_back(read_lesson_run(runs / "lesson-gradient", "gradient-run",
                                          "Watch the red (tension) grow at the centre, and the crack open."));
      const nlohmann::json crack = summary.value("crack", nlohmann::json::object());
      step.questions.push_back(
        {"Predict: where does the first bond break, near the centre or near the edge?",
         "Near the " + reports::html_escape(crack.value("initiation", std::string("?"))) +
           ": the first break at r/R = " + reports::format_number(crack.value("initiation_r_over_R", 0.0)) +
           ", t = " + reports::format_number(crack.value("initiation_time", 0.0)) + ". " +
           check_answer(summary, "crack.initiation_r_over_R")});
      steps.push_back(std::move(step));
    }
    const std::string page = reports::lesson_page_html(steps, rundir::version_line());
    rundir::write_file_atomically(lesson / "index.html", [&](std::ostream &o) { o << page; });
    log << "lesson: " << (lesson / "index.html").string() << " (" << page.size() / 1024 << " KB, " << steps.size()
        << " steps)\n";
    return rundir::exit_status::success;
  }
} // namespace swellcheck::pipeline
