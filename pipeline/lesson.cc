#include "pipeline/lesson.h"

#include "pipeline/pipeline.h"
#include "pipeline/scene.h"
#include "reports/html_page.h"
#include "reports/lesson_page.h"
#include "reports/report_inputs.h"
#include "reports/gnuplot_chart.h"
#include "reports/stress_charts.h"
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"
#include "rundir/run_directory.h"
#include "rundir/version.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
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
       // The uniform scene's rate: at the gradient's 1e-5 the start's
       // impulse alone loads the bonds to 11% of their strength, past the
       // check's 10%.
       small_sample + "subsection Loading\n  set swelling field = uniform\n  set swelling rate = 2e-6\nend\n"
                      "subsection Integration\n  set end condition = end time\n  set end time = 1000\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 1000\nend\n"
                      "subsection Output\n  set snapshot interval = 100\nend\n"},
      {"lesson-shrinkage",
       small_sample + "subsection Loading\n  set swelling rate = -1e-5\nend\n"
                      "subsection Integration\n  set end time = 600\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
                      "subsection Output\n  set snapshot interval = 20\nend\n"},
      {"lesson-gradient",
       small_sample + "subsection Loading\n  set swelling rate = 1e-5\nend\n"
                      "subsection Integration\n  set end time = 600\nend\n"
                      "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
                      "subsection Output\n  set snapshot interval = 20\nend\n"},
    };

    /// The entry named `name` of document[list], an array of {"name": ...}
    /// objects (summary.json's checks, findings.json's findings); null when
    /// none. Points into `document`.
    const nlohmann::json *named(const nlohmann::json &document, const char *list, const std::string &name)
    {
      if (document.is_object() && document.contains(list) && document[list].is_array())
        for (const auto &entry : document[list])
          if (entry.is_object() && entry.value("name", "") == name)
            return &entry;
      return nullptr;
    }

    /// The number an entry holds; NaN when there is none.
    double value_of(const nlohmann::json *entry)
    {
      return entry && entry->contains("value") && (*entry)["value"].is_number() ? (*entry)["value"].get<double>()
                                                                               : std::nan("");
    }

    nlohmann::json findings_of(const std::filesystem::path &dir)
    {
      return rundir::read_json_file(dir / "continuum/findings.json");
    }

    /// A finding of the continuum stage (continuum/findings.json) by name:
    /// its value and explanation.
    std::string finding_answer(const std::filesystem::path &dir, const std::string &name)
    {
      const nlohmann::json findings = findings_of(dir);
      if (const nlohmann::json *f = named(findings, "findings", name))
        return reports::html_escape(name) + " = " + reports::format_number(f->value("value", 0.0)) + ": " +
               reports::html_escape(f->value("explanation", ""));
      return reports::html_escape(name) + ": not among this run's findings";
    }

    /// A check of a run's summary.json: its value and note, as an answer quotes them.
    std::string check_answer(const nlohmann::json &summary, const std::string &name)
    {
      if (const nlohmann::json *check = named(summary, "checks", name))
        return "<code>" + reports::html_escape(name) + "</code> = " +
               reports::format_number(check->value("value", 0.0)) + " (" +
               (check->value("pass", false) ? "pass" : "FAIL") + "): " +
               reports::html_escape(check->value("note", ""));
      return "<code>" + reports::html_escape(name) + "</code>: not in this run's summary";
    }

    /// What an answer says first when the run lacks the value it rests on
    /// (a NaN compares false and would have picked one side of a question).
    const std::string not_measured = "Not measured in this run";

    /// A check's value in a run's summary.json; NaN when the run has none.
    double check_value(const nlohmann::json &summary, const std::string &name)
    {
      return value_of(named(summary, "checks", name));
    }

    /// A continuum finding's value; NaN when the run has none.
    double finding_value(const std::filesystem::path &dir, const std::string &name)
    {
      const nlohmann::json findings = findings_of(dir);
      return value_of(named(findings, "findings", name));
    }
  } // namespace

  int run_lesson(const std::filesystem::path &out, std::ostream &log)
  {
    rundir::require_writable_directory(out, "--out");
    const std::filesystem::path lesson = out / "lesson";
    // An earlier lesson's page goes first: a run that fails leaves no page
    // that looks like this run's.
    std::filesystem::remove(lesson / "index.html");
    std::vector<std::string>    scene_files;
    for (const auto &scene : lesson_scenes)
      {
        rundir::write_file_atomically(lesson / "scenes" / (scene.name + ".prm"),
                                      [&](std::ostream &o) { o << scene.prm; });
        scene_files.push_back((lesson / "scenes" / (scene.name + ".prm")).string());
      }
    const int status = run_verify(scene_files, lesson / "runs", log);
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
      step.runs.push_back(reports::read_lesson_run(runs / "lesson-one-particle", "one-particle-run",
                                          "The whole sample; the forces are around the swelling disk."));
      step.questions.push_back(
        {"Predict: are the ring (orthoradial) bonds around the swelling disk in compression or in tension?",
         // Positive: the ring's mean force has the sign opposite to the radial
         // bonds', which are compressed when most have the expected sign.
         [&] {
           const double ring = check_value(summary, "single_particle.ring_mean_force_over_radial");
           const double radial = check_value(summary, "single_particle.radial_bonds_with_expected_sign");
           if (std::isnan(ring) || std::isnan(radial))
             return not_measured;
           return std::string(ring > 0.0 && radial > 0.5 ? "Tension" : "Not tension in this run");
         }() +
           ". From this run: " + check_answer(summary, "single_particle.ring_mean_force_over_radial") +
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
      step.runs.push_back(reports::read_lesson_run(runs / "lesson-homothety", "homothety-run",
                                          "R(t) grows like exp(alpha t); the forces stay far below the bonds' strength."));
      step.questions.push_back(
        {"Predict: how large do the bond forces get, compared with the bonds' strength f<sub>n</sub><sup>y</sup>?",
         [&] {
           const double largest = check_value(summary, "uniform.max_force_over_yield");
           if (std::isnan(largest))
             return not_measured + ". From this run: " + check_answer(summary, "uniform.max_force_over_yield");
           return (largest < 0.1   ? std::string("Small: at most ") + reports::format_number(100.0 * largest) +
                                        " % of it"
                   : largest < 1.0 ? std::string("Below it, but not small: up to ") +
                                        reports::format_number(100.0 * largest) + " % of it"
                                   : std::string("As large as the strength: bonds break")) +
                  ". From this run: " + check_answer(summary, "uniform.max_force_over_yield");
         }()});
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
      step.runs.push_back(reports::read_lesson_run(runs / "lesson-gradient", "gradient-run",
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
    const auto gradient = runs / "lesson-gradient";
    const nlohmann::json gradient_summary = summary_of("lesson-gradient");
    const nlohmann::json fit = gradient_summary.value("fit", nlohmann::json::object());
    {
      // The snapshot nearest the last time the fit of E used.
      const reports::LessonRun &run = steps.back().runs.front();
      const auto fit_times = fit.value("fit_times", std::vector<double>{});
      const double wanted = fit_times.empty() ? 0.0 : fit_times.back();
      std::size_t  nearest = 0;
      for (std::size_t k = 0; k < run.snapshots.size(); ++k)
        if (std::abs(run.snapshots[k].time - wanted) < std::abs(run.snapshots[nearest].time - wanted))
          nearest = k;
      reports::LessonStep step;
      step.id    = "coarse-graining";
      step.title = "From contact forces to a stress";
      step.text  = "<p>A stress is a force per length averaged over many contacts: over an annulus of area A, "
                   "sigma = (1/A) sum of f<sub>n</sub> L n&otimes;n over its bonds (Love-Weber; L the branch "
                   "length, n its direction, compression positive). Move the annulus width: narrow annuli "
                   "resolve the profile but hold few bonds, so their scatter (the standard error between eight "
                   "sectors, the bars) grows; wide annuli are smooth but blur the profile. The slider of step 3 "
                   "moves the snapshot; dashed, the continuum at the same time.</p>";
      step.coarse_graining.push_back({run.id, nearest});
      // The continuum beside it: the rate-exact solution at the sample's own E.
      reports::add_continuum_profiles(steps.back().runs.front(), gradient, fit.value("E_independent", 1.0));
      step.questions.push_back(
        {"Predict: at the centre, is sigma<sub>tt</sub> in compression or in tension under swelling?",
         [&] {
           // The innermost annulus at the fit's last time, compression
           // positive: its sign is the answer.
           const rundir::CsvTable profiles = rundir::CsvTable::read(gradient / "compare/profiles.csv");
           double centre_tt = std::nan(""), centre_r = 1e300, last = -1.0;
           for (std::size_t row = 0; row < profiles.rows(); ++row)
             if (profiles.number(row, "used_in_fit") != 0.0)
               last = std::max(last, profiles.number(row, "t"));
           for (std::size_t row = 0; row < profiles.rows(); ++row)
             if (profiles.number(row, "t") == last && profiles.number(row, "r_over_R") < centre_r)
               centre_r = profiles.number(row, "r_over_R"), centre_tt = profiles.number(row, "sigma_tt");
           return std::string(std::isnan(centre_tt) ? "Not measured" : centre_tt < 0.0 ? "Tension" : "Compression") +
                  " in this run: sigma<sub>tt</sub> = " +
                  reports::format_number(centre_tt) + " in the innermost annulus (compression positive). It crosses "
                  "zero at r/R = " + reports::format_number(check_value(gradient_summary, "profile.sigma_tt_zero_crossing_r_over_R")) +
                  " (the continuum: 1/2).";
         }()});
      steps.push_back(std::move(step));
    }
    {
      reports::LessonStep step;
      step.id    = "continuum";
      step.title = "The continuum with metric change";
      step.text  = "<p>The continuum model: each material element wants to grow by its swelling (a metric "
                   "change), elasticity resists the incompatibility, and the stress follows. The paper writes "
                   "rate equations and gives a closed form (Eq. 8); swellcheck solves the same rate equations "
                   "exactly and by finite elements. Below, the DEM's profiles (points) against both.</p>";
      step.figures = "<figure>" + reports::svg_for_html(
                                     reports::render_chart_svg(
                                       reports::stress_profile_chart(
                                         rundir::CsvTable::read(gradient / "compare/profiles.csv"),
                                         rundir::CsvTable::read(gradient / "compare/models.csv"),
                                         rundir::CsvTable::read(gradient / "compare/stress_growth.csv"),
                                         fit.value("E_independent", 1.0))
                                         .chart),
                                     "lesson-profiles-") +
                     "<figcaption>Normalised stresses at the fit times: DEM annuli, the solution of the rate "
                     "equations and Eq. 8.</figcaption></figure>\n";
      step.questions.push_back(
        {"Predict: Eq. 8 and the exact solution of the same rate equations have the same shapes. Do they have "
         "the same amplitude?",
         [&] {
           const double ratio = finding_value(gradient, "stress amplitude ratio paper / rate-exact, first order");
           return std::string(std::isnan(ratio)                 ? not_measured
                              : std::abs(ratio - 1.0) > 0.05 ? "No, " + reports::format_number(ratio) + " times"
                                                             : "Yes") +
                  ": ";
         }() + finding_answer(gradient, "stress amplitude ratio paper / rate-exact, first order") +
           " And the finite elements against the exact solution: " +
           finding_answer(gradient, "fe sigma_rr max relative error against rate-exact at end time")});
      steps.push_back(std::move(step));
    }
    {
      reports::LessonStep step;
      step.id    = "modulus";
      step.title = "Fitting E to the profiles";
      step.text  = "<p>The DEM has no E of its own: its bonds have stiffnesses. Fitting the continuum's profiles to "
                   "the DEM's gives an effective modulus, and an independent elastic test of the same sample "
                   "(strain through its boundary) gives another. They should agree if the continuum is right.</p>";
      const auto ci = fit.value("E_ci95", std::vector<double>{0.0, 0.0});
      step.questions.push_back(
        {"Predict: which fit agrees with the sample's own modulus, the one against Eq. 8 or the one against the "
         "exact solution?",
         [&] {
           const double E = fit.value("E", 0.0), E_paper = fit.value("E_paper", 0.0);
           const double E_own = fit.value("E_independent", 0.0);
           return std::string(std::abs(E - E_own) <= std::abs(E_paper - E_own) ? "The exact solution's"
                                                                               : "Eq. 8's") +
                  " in this run: E = ";
         }() + reports::format_number(fit.value("E", 0.0)) + " [" +
           reports::format_number(ci.at(0)) + ", " + reports::format_number(ci.at(1)) + "] against E<sub>independent</sub> = " +
           reports::format_number(fit.value("E_independent", 0.0)) + "; against Eq. 8 E<sub>paper</sub> = " +
           reports::format_number(fit.value("E_paper", 0.0)) + ", " +
           reports::format_number(fit.value("E_paper", 0.0) / fit.value("E", 1.0)) +
           " times the first: at the same E, Eq. 8's stresses are " +
           reports::format_number(fit.value("E", 1.0) / fit.value("E_paper", 1.0)) + " times the exact solution's."});
      steps.push_back(std::move(step));
    }
    {
      const nlohmann::json strength = gradient_summary.value("strength", nlohmann::json::object());
      reports::LessonStep  step;
      // The tensions of the last snapshot before the first break.
      {
        reports::LessonRun &run = steps[2].runs.front();
        run.normal_yield_force = Scene::load((lesson / "scenes/lesson-gradient.prm").string())
                                   .dem_parameters().contact.normal_yield_force;
        const double first_break =
          gradient_summary.value("crack", nlohmann::json::object()).value("initiation_time", 1e300);
        std::size_t before = 0;
        for (std::size_t k = 0; k < run.snapshots.size(); ++k)
          if (run.snapshots[k].time < first_break)
            before = k;
        step.tension_histograms.push_back({run.id, before});
      }
      step.id    = "strength";
      step.title = "Strength: the strongest contact, not the mean";
      step.text  = "<p>If every bond carried the same force, the sample would fail at the theoretical strength "
                   "sigma<sub>th</sub> = n<sub>c</sub> &lang;l&rang; f<sub>n</sub><sup>y</sup> (bonds per area times "
                   "branch length times bond strength). But forces go through chains: the strongest bond reaches "
                   "f<sub>n</sub><sup>y</sup> long before the mean does. Below, the tensions of the bonds "
                   "just before the first break.</p>";
      step.questions.push_back(
        {"Predict: how much larger is the theoretical strength than the stress at which the first bond breaks?",
         "sigma<sub>th</sub> / sigma<sup>y</sup> = " + reports::format_number(strength.value("ratio", 0.0)) +
           " (sigma<sub>th</sub> = " + reports::format_number(strength.value("sigma_th", 0.0)) +
           ", sigma<sup>y</sup> = " + reports::format_number(strength.value("sigma_y", 0.0)) +
           "); the strongest tensile force of the failure zone is " +
           reports::format_number(strength.value("force_ratio", 0.0)) +
           " times the mean there. The paper: 4.3 and 5, on a larger sample (the ratio grows with the size)."});
      steps.push_back(std::move(step));
    }
    {
      const nlohmann::json summary = summary_of("lesson-shrinkage");
      const nlohmann::json crack   = summary.value("crack", nlohmann::json::object());
      reports::LessonStep  step;
      step.id    = "cracks";
      step.title = "Cracks: swelling against shrinkage";
      step.text  = "<p>Reverse the rate: the outside now shrinks faster than the inside, and the tension moves "
                   "to the rim, along the circumference. Compare with the swelling run of step 3.</p>";
      step.runs.push_back(reports::read_lesson_run(runs / "lesson-shrinkage", "shrinkage-run",
                                          "Shrinkage: the rim is stretched along its circumference."));
      step.questions.push_back(
        {"Predict: under shrinkage, where does the first crack start, and which way does it run?",
         "At the " + reports::html_escape(crack.value("initiation", std::string("?"))) + ": r/R = " +
           reports::format_number(crack.value("initiation_r_over_R", 0.0)) + ", t = " +
           reports::format_number(crack.value("initiation_time", 0.0)) +
           ", " +
           [&] {
             // Which way the main crack ran from its first break, in r/R.
             const nlohmann::json main = crack.value("main_crack", nlohmann::json());
             if (!main.is_object())
               return std::string("and no crack ran from it in this run.");
             const double first = main.value("first_r_over_R", 0.0);
             const double inward = first - main.value("r_over_R_min", first);
             const double outward = main.value("r_over_R_max", first) - first;
             return std::string("and the main crack ran ") + (inward > outward ? "inward" : "outward") + ", to r/R = " +
                    reports::format_number(inward > outward ? main.value("r_over_R_min", first)
                                                            : main.value("r_over_R_max", first)) +
                    " (" + std::to_string(main.value("breaks", 0)) + " breaks). Step 3's swelling run for comparison.";
           }()});
      steps.push_back(std::move(step));
    }
    const std::string page = reports::lesson_page_html(steps, rundir::version_line());
    rundir::write_file_atomically(lesson / "index.html", [&](std::ostream &o) { o << page; });
    log << "lesson: " << (lesson / "index.html").string() << " (" << page.size() / 1024 << " KB, " << steps.size()
        << " steps)\n";
    return rundir::exit_status::success;
  }
} // namespace swellcheck::pipeline
