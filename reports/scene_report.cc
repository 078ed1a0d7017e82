#include "reports/scene_report.h"

#include "reports/html_page.h"
#include "reports/particle_pictures.h"

#include "compare/paper_numbers.h"

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace swellcheck::reports
{
  namespace
  {
    using json = nlohmann::json;

    constexpr double not_available = std::numeric_limits<double>::quiet_NaN();

    // A number of the summary, NaN if absent (shown as a dash).
    double number_at(const json &object, const std::string &key)
    {
      if (!object.is_object())
        return not_available;
      const auto found = object.find(key);
      return found != object.end() && found->is_number() ? found->get<double>() : not_available;
    }

    const json &object_at(const json &object, const std::string &key)
    {
      static const json empty = json::object();
      if (!object.is_object())
        return empty;
      const auto found = object.find(key);
      return found != object.end() && found->is_object() ? *found : empty;
    }

    std::string text_at(const json &object, const std::string &key, const std::string &fallback = "—")
    {
      if (!object.is_object())
        return fallback;
      const auto found = object.find(key);
      return found != object.end() && found->is_string() ? found->get<std::string>() : fallback;
    }

    std::string number_cell(const double value, const int digits = 4)
    {
      return "<td class=\"number\">" + format_number(value, digits) + "</td>";
    }

    std::string interval(const json &object, const std::string &key)
    {
      if (!object.is_object() || !object.contains(key) || !object.at(key).is_array() ||
          object.at(key).size() != 2 || !object.at(key)[0].is_number() || !object.at(key)[1].is_number())
        return "—";
      return "[" + format_number(object.at(key)[0].get<double>()) + ", " +
             format_number(object.at(key)[1].get<double>()) + "]";
    }

    std::string figure(const std::string &id, const std::string &svg, const std::string &caption)
    {
      return "<figure id=\"" + id + "\">\n" + svg_for_html(svg, id + "-") + "\n<figcaption>" +
             caption + "</figcaption>\n</figure>\n";
    }

    std::string section(const std::string &id, const std::string &heading, const std::string &content)
    {
      return "<section id=\"" + id + "\">\n<h2>" + html_escape(heading) + "</h2>\n" + content +
             "</section>\n";
    }

    // One row per check of a checks array (summary.json's, engines.json's).
    std::vector<std::vector<std::string>> check_rows(const json &checks)
    {
      std::vector<std::vector<std::string>> rows;
      if (checks.is_array())
        for (const auto &check : checks)
          {
            const bool pass       = check.value("pass", false);
            const bool advisory   = check.value("advisory", false);
            const bool applicable = check.value("applicable", true);
            const std::string reason = text_at(check, "reason", "");
            const std::string note =
              html_escape(text_at(check, "note", "")) +
              (reason.empty() ? "" : "<br><strong>" + html_escape(reason) + "</strong>");
            rows.push_back({"<code>" + html_escape(text_at(check, "name")) + "</code>",
                            number_cell(number_at(check, "value"), 6),
                            number_cell(number_at(check, "reference"), 6),
                            number_cell(number_at(check, "tolerance"), 6),
                            html_escape(text_at(check, "kind")),
                            applicable ? verdict_badge(pass, std::string(pass ? "pass" : "FAIL") +
                                                               (advisory ? " (advisory)" : ""))
                                       : "<td>n/a</td>",
                            note});
          }
      return rows;
    }

    const std::vector<std::string> check_header = {"check", "value", "reference", "tolerance", "kind", "pass", "note"};

    std::string checks_section(const json &summary)
    {
      const auto rows = check_rows(summary.contains("checks") ? summary.at("checks") : json());
      const std::string verdict = text_at(summary, "verdict", "unknown");
      return section(
        "checks", "Verdict and checks",
        "<p>Verdict: " + verdict_badge(verdict == "pass", verdict) + " (" +
          std::to_string(rows.size()) +
          " checks; the verdict is pass only if every check passes, advisory checks aside: "
          "they show a claim of the paper the model cannot meet, and the note says why; a check "
          "marked n/a does not apply to this scene, and the reason says why).</p>\n" +
          html_table(check_header, rows, "checks"));
    }

    // Another engine's run beside swellcheck's on the same sample
    // (engines.json, pipeline/engine_side_by_side.h).
    std::string engines_section(const SceneReport &report)
    {
      const json &e = report.engines;
      if (!e.is_object() || !e.contains("engines") || !e.at("engines").is_array() || e.at("engines").size() != 2)
        return "";
      const json &s = e.at("engines")[0], &o = e.at("engines")[1];
      const auto both = [&](const std::string &label, const std::function<std::string(const json &)> &cell) {
        return std::vector<std::string>{label, cell(s), cell(o)};
      };
      const auto number_of = [](const std::string &key, const int digits = 6) {
        return [key, digits](const json &n) { return number_cell(number_at(n, key), digits); };
      };
      const auto text_of = [](const std::string &key) {
        return [key](const json &n) { return "<td>" + html_escape(text_at(n, key)) + "</td>"; };
      };
      const auto first_break = [](const std::string &key) {
        return [key](const json &n) {
          return n.contains("first_break") && n.at("first_break").is_object()
                   ? number_cell(number_at(n.at("first_break"), key), 6)
                   : std::string("<td>no break</td>");
        };
      };
      const auto bond = [](const json &n) {
        if (!n.contains("first_break") || !n.at("first_break").is_object())
          return std::string("<td>—</td>");
        const json &b = n.at("first_break");
        return "<td>" + format_number(number_at(b, "i"), 8) + "–" + format_number(number_at(b, "j"), 8) + "</td>";
      };
      const std::vector<std::vector<std::string>> rows = {
        both("engine", text_of("engine")),
        both("verdict", [](const json &n) {
          const std::string v = text_at(n, "verdict", "unknown");
          return verdict_badge(v == "pass", v);
        }),
        both("E against rate-exact", number_of("E")),
        both("E<sub>independent</sub> (the sample's, the same for both)", number_of("E_independent")),
        both("first break: t", first_break("t")),
        both("first break: bond (particle ids)", bond),
        both("first break: x", first_break("x")),
        both("first break: y", first_break("y")),
        both("first break: r / R", first_break("r_over_R")),
        both("crack starts at", text_of("crack_initiation")),
        both("main crack's extent (r/R)", number_of("crack_advance", 4)),
        both("bonds broken by the end", number_of("breaks")),
        both("ratio σ<sub>th</sub><sup>y</sup> / σ<sup>y</sup>", number_of("strength_ratio")),
        both("force ratio, failure zone", number_of("force_ratio")),
        both("yield rule", text_of("yield_rule")),
        both("DEM wall time (s)", number_of("dem_wall_s", 4)),
        both("DEM steps", number_of("steps", 8)),
        both("particle-steps per second", number_of("particle_steps_per_second", 4)),
      };
      const std::string reference = text_at(e, "reference_run", "");
      const std::string agreement = text_at(e, "agreement", "unknown");
      std::string figures;
      if (!report.figures.engines_radius_svg.empty())
        figures += figure("fig-engines-radius", report.figures.engines_radius_svg,
                          "R(t)/R<sub>0</sub> of both engines (the edge ring), each over its whole run.");
      if (!report.figures.engines_sigma_svg.empty())
        figures += figure("fig-engines-sigma", report.figures.engines_sigma_svg,
                          "σ<sub>max</sub>(t), the largest tensile coarse-grained stress, of both engines.");
      if (!report.figures.engines_reference_crack_svg.empty() && !report.figures.crack_svg.empty())
        figures += "<div class=\"side-by-side\">" +
                   figure("fig-engines-crack-reference", report.figures.engines_reference_crack_svg,
                          "The crack pattern of " + html_escape(text_at(s, "engine")) + " at its end.") +
                   figure("fig-engines-crack", report.figures.crack_svg,
                          "The crack pattern of " + html_escape(text_at(o, "engine")) + " (this run) at its end.") +
                   "</div>\n";
      return section(
        "engines", "Side by side: " + text_at(o, "engine") + " and " + text_at(s, "engine"),
        "<p>The same scene on the same sample (the same hash), run by each engine; swellcheck's run is <a href=\"../" +
          html_escape(reference) + "/report/index.html\">" + html_escape(reference) +
          "</a>. Agreement: " + verdict_badge(agreement == "pass", agreement) +
          ". The quasi-static quantities are held to ten times the laws' second-order difference; the "
          "cascade after the first break is dynamic and only reported (advisory)." +
          std::string(text_at(o, "engine").rfind("yade", 0) != 0 ? "</p>\n" : "") +
          std::string(text_at(o, "engine").rfind("yade", 0) != 0 ? "" : " Where the models "
          "differ: YADE's shear and rolling springs are incremental (swellcheck's follow body-fixed "
          "edge points and carry the geometric term of a turning normal); its disks are spheres held in "
          "the plane with the disks' mass and inertia; its damping is swellcheck's viscous contact "
          "damping added by a hook, on velocities half a step behind; the yield rule is swellcheck's "
          "&zeta; applied by the hook unless the run says <code>native</code> (YADE's tension and "
          "Mohr-Coulomb limits, no combined or moment term).</p>\n") +
          html_table({"quantity", text_at(s, "engine"), text_at(o, "engine")}, rows) +
          html_table(check_header, check_rows(e.contains("checks") ? e.at("checks") : json()), "engine-checks") +
          figures);
    }

    // The paper's reported numbers, apart from the verdict.
    std::string reproduction_section(const json &summary)
    {
      if (!summary.contains("reproduction") || !summary.at("reproduction").is_array() ||
          summary.at("reproduction").empty())
        return "";
      return section(
        "reproduction", "The paper's numbers (reproduction, not in the verdict)",
        "<p>The numbers the paper reports, against this run. A claim is reproduced when the "
        "paper's value lies inside the run's own uncertainty interval (not inside a tolerance); "
        "the reason says what is known about the difference. These do not decide the exit "
        "status unless verify ran with --require-reproduction: the verification checks above "
        "do.</p>\n" +
          reproduction_table_html(summary.at("reproduction")));
    }

    std::string sample_section(const SceneReport &report)
    {
      const json &sample = object_at(report.summary, "sample");
      const json &paper  = object_at(sample, "paper");
      const std::string table = html_table(
        {"quantity", "this sample", "paper"},
        {{"particles", number_cell(number_at(sample, "n_particles"), 6), "<td class=\"number\">1133</td>"},
         {"solid fraction", number_cell(number_at(sample, "solid_fraction")),
          number_cell(number_at(paper, "solid_fraction"))},
         {"coordination number z", number_cell(number_at(sample, "coordination")),
          number_cell(number_at(paper, "coordination"))},
         {"initial radius R<sub>0</sub> (D<sub>min</sub> = 1)", number_cell(number_at(sample, "R0")),
          "<td>—</td>"}});
      return section(
        "sample", "The sample (paper Fig. 1a)",
        figure("fig-sample", report.figures.sample_svg,
               "The bonded sample at t = " + format_number(report.figures.sample_time) +
                 ": every disk to scale (diameters in units of the smallest, D<sub>min</sub> = 1) "
                 "and every bonded contact as a line between the two centres. Look for a dense, "
                 "disordered packing without holes or unbonded islands: the bonds should reach "
                 "every disk.") +
          table);
    }

    // Every snapshot of the run, moved through by a slider (the lesson's).
    std::string over_time_section(const SceneReport &report)
    {
      if (report.over_time.empty())
        return "";
      std::vector<const LessonRun *> runs;
      std::string                    widgets;
      for (const auto &run : report.over_time)
        {
          widgets += snapshot_slider_html(run);
          // The profiles at the slider's snapshot, against the continuum.
          if (!run.continuum.empty())
            widgets += coarse_graining_html({run.id, 0});
          runs.push_back(&run);
        }
      return section("over-time", "The run over time",
                     "<p>Every snapshot of the run: move the slider or press play. Normal forces in blue "
                     "(compression) and red (tension), the width growing with |f<sub>n</sub>|; below, "
                     "R(t)/R<sub>0</sub> with the snapshot's time and, for the gradient scenes, the "
                     "coarse-grained sigma<sub>rr</sub>, sigma<sub>tt</sub> of that snapshot (annuli of the "
                     "width chosen, the bars the standard error between eight sectors) against the "
                     "continuum (dashed: the rate-exact solution at E<sub>independent</sub>, scaled from its "
                     "nearest output time).</p>\n" +
                       widgets + snapshot_sliders_script(runs));
    }

    std::string forces_section(const SceneReport &report)
    {
      const SceneFigures &f = report.figures;
      return section(
        "forces", "Normal forces before failure (paper Fig. 3)",
        figure("fig-forces", f.forces_svg,
               "Normal contact forces at t = " + format_number(f.forces_time) +
                 (object_at(report.summary, "crack").empty()
                    ? std::string(", the final state (no bond broke)")
                    : std::string(", the last snapshot before the first bond broke")) +
                 ": tensile contacts "
                 "(f<sub>n</sub> &lt; 0, compression positive) in red, compressive ones in blue, "
                 "the line width proportional to |f<sub>n</sub>| (the widest, " +
                 format_number(largest_force_line_width) + " px, is |f<sub>n</sub>| = " +
                 format_number(f.largest_normal_force) +
                 ", E<sub>n</sub> = 1). On swelling with a radial gradient look for tension "
                 "concentrated towards the centre and compression along the edge (hoop); on "
                 "shrinkage the reverse. The forces are carried by chains, not evenly: the "
                 "disorder the continuum averages out."));
    }

    std::string profiles_section(const SceneReport &report)
    {
      const SceneFigures &f   = report.figures;
      const json         &fit = object_at(report.summary, "fit");
      if (f.profiles_svg.empty())
        return section("profiles", "Stress profiles (paper Fig. 5)",
                       "<p class=\"note\">No snapshot was used in the fit of E: nothing to draw.</p>\n");
      return section(
        "profiles", "Stress profiles (paper Fig. 5)",
        figure("fig-profiles", f.profiles_svg,
               "Radial (left) and hoop (right) stress against r/R at the snapshots used in the fit "
               "of E, each divided by σ<sub>max</sub>, the largest tension of the rate-exact "
               "model at the same time with the sample's independent modulus E<sub>independent</sub> = " +
                 format_number(number_at(fit, "E_independent")) +
                 " (compression positive, so tension is negative). DEM points are annulus "
                 "averages with error bars of one standard error (sectors); the continuum curves "
                 "the fits used (compare/models.csv, the same rule for nu as the continuum stage) are "
                 "drawn at t = " +
                 format_number(f.profiles_continuum_time) +
                 " and normalised the same way (normalised, they change only at order αt in "
                 "time). Look for the DEM points collapsing on one curve, on the rate-exact "
                 "curve scaled by E/E<sub>independent</sub> = " +
                 format_number(number_at(fit, "E") / number_at(fit, "E_independent"), 3) +
                 ", σ<sub>θθ</sub> changing sign near r/R = 1/2, and the paper's Eq. 8 lying at "
                 "twice the rate-exact amplitude."));
    }

    std::string growth_section(const SceneReport &report)
    {
      const SceneFigures &f = report.figures;
      const json         &crack = object_at(report.summary, "crack");
      return section(
        "growth", "Radius and growth of the tension (paper Fig. 6)",
        figure("fig-radius", f.radius_svg,
               "The sample's radius R(t)/R<sub>0</sub>: the DEM's edge ring (the checked one) and "
               "its second-moment radius, against the parameter-free prediction "
               "1/(1 − 2αt/3) of the swelling field. Look for the DEM points on the line up to "
               "the first break (dashed red line" +
                 (std::isfinite(number_at(crack, "initiation_time"))
                    ? ", t = " + format_number(number_at(crack, "initiation_time"))
                    : std::string(", none here")) +
                 "); after it the cracks open and the sample grows faster.") +
          figure("fig-growth", f.growth_svg,
                 "The largest tension σ<sub>max</sub>(t) before the first break: from each "
                 "snapshot's own fit of E times the rate-exact σ<sub>max</sub> at E = 1 (filled), "
                 "read directly in the annulus of the maximum (open), its least-squares line "
                 "σ<sub>max</sub> = " + format_number(f.growth_intercept) + " + " +
                 format_number(f.growth_slope) + " t (R<sup>2</sup> = " +
                 format_number(f.growth_r_squared) +
                 "), and the rate-exact σ<sub>max</sub> at E<sub>independent</sub> (dashed). Look "
                 "for a straight line through the origin: the response is elastic and linear up "
                 "to failure."));
    }

    std::string crack_section(const SceneReport &report)
    {
      const json       &crack = object_at(report.summary, "crack");
      const std::string table =
        crack.empty()
          ? "<p class=\"note\">No bond broke in this run: no crack, no strength.</p>\n"
          : html_table({"initiation", "r/R of the first break", "time of the first break", "breaks"},
                       {{html_escape(text_at(crack, "initiation")),
                         number_cell(number_at(crack, "initiation_r_over_R")),
                         number_cell(number_at(crack, "initiation_time")),
                         number_cell(number_at(crack, "breaks"), 6)}});
      return section(
        "crack", "The crack pattern (paper Fig. 4)",
        figure("fig-crack", report.figures.crack_svg,
               "Every broken bond (dem/breaks.csv) at its position, coloured by the time it broke, "
               "over the disks of the final state (t = " +
                 format_number(report.figures.crack_time) +
                 "). On swelling look for cracks that start at the centre and run outward; on "
                 "shrinkage for cracks that start at the edge and run inward.") +
          table);
    }

    std::string strength_section(const json &summary)
    {
      const json &strength = object_at(summary, "strength");
      if (strength.empty())
        return section("strength", "Tensile strength (paper Eq. 10)",
                       "<p class=\"note\">No bond broke: the tensile strength was not reached.</p>\n");
      const json &paper = object_at(strength, "paper");
      return section(
        "strength", "Tensile strength (paper Eq. 10)",
        "<p>σ<sup>y</sup>: the largest tension at the first break; σ<sub>th</sub><sup>y</sup> = "
        "n<sub>c</sub> ⟨l⟩ f<sub>n</sub><sup>y</sup>, the theoretical strength if every bond "
        "carried the yield force; the force ratio: the strongest tensile force at failure over the "
        "mean tensile force of the failure zone (the bonds near the first break), the one set "
        "against the paper's number, and of the whole sample, shown beside it. The paper finds the theoretical strength about " +
          format_number(compare::paper::strength_ratio) +
          " times the measured one and explains it by the force ratio, about " +
          format_number(compare::paper::force_ratio) + ": failure starts in the strongest chains.</p>\n" +
          html_table({"quantity", "this run", "paper"},
                     {{"σ<sup>y</sup> (E<sub>n</sub> = 1)", number_cell(number_at(strength, "sigma_y")), "<td>—</td>"},
                      {"σ<sub>th</sub><sup>y</sup> = n<sub>c</sub> ⟨l⟩ f<sub>n</sub><sup>y</sup>",
                       number_cell(number_at(strength, "sigma_th")), "<td>—</td>"},
                      {"n<sub>c</sub> (contacts per unit area)", number_cell(number_at(strength, "n_c")), "<td>—</td>"},
                      {"⟨l⟩ (mean branch length)", number_cell(number_at(strength, "mean_branch_length")), "<td>—</td>"},
                      {"ratio σ<sub>th</sub><sup>y</sup> / σ<sup>y</sup>", number_cell(number_at(strength, "ratio")),
                       number_cell(number_at(paper, "ratio"))},
                      {"force ratio, failure zone (strongest / mean tensile)",
                       number_cell(number_at(strength, "force_ratio")), number_cell(number_at(paper, "force_ratio"))},
                      {"force ratio, whole sample", number_cell(number_at(strength, "force_ratio_sample")),
                       "<td>—</td>"}}));
    }

    std::string findings_rows_table(const json &findings)
    {
      std::vector<std::vector<std::string>> rows;
      if (findings.is_array())
        for (const auto &finding : findings)
          rows.push_back({html_escape(text_at(finding, "name")),
                          number_cell(number_at(finding, "value"), 6),
                          html_escape(text_at(finding, "explanation", ""))});
      return html_table({"finding", "value", "explanation"}, rows);
    }

    std::string moduli_section(const json &summary)
    {
      const json &fit = object_at(summary, "fit");
      std::string fit_times;
      if (fit.contains("fit_times") && fit.at("fit_times").is_array())
        for (const auto &t : fit.at("fit_times"))
          fit_times += (fit_times.empty() ? "" : ", ") + format_number(t.get<double>());
      return section(
        "moduli", "Elastic modulus: fitted and independent",
        "<p>E fitted to the DEM stress profiles at the fit times (t = " + fit_times +
          ") by least squares against the rate-exact solution and against the paper's Eq. 8, "
          "with 95% intervals; E<sub>independent</sub> and ν from a separate elastic test of the "
          "same sample (isotropic and pure-shear strain through its boundary).</p>\n" +
          html_table({"modulus", "value", "95% interval"},
                     {{"E against rate-exact", number_cell(number_at(fit, "E")), interval(fit, "E_ci95")},
                      {"E against the paper's Eq. 8", number_cell(number_at(fit, "E_paper")),
                       interval(fit, "E_paper_ci95")},
                      {"E<sub>independent</sub>", number_cell(number_at(fit, "E_independent")), "—"},
                      {"ν<sub>independent</sub>", number_cell(number_at(fit, "nu_independent")), "—"},
                      {"relative rms residual of the rate-exact fit",
                       number_cell(number_at(fit, "relative_rms_residual")), "—"}}) +
          "<h3>Findings of the comparison</h3>\n" +
          findings_rows_table(summary.contains("findings") ? summary.at("findings") : json::array()));
    }

    std::string continuum_section(const json &summary)
    {
      return section(
        "continuum", "Continuum findings: Eq. 8, the rate-exact solution and FE",
        "<p>The paper's closed form (Eq. 8) against the solution of the stated rate equations "
        "(rate-exact, a Chebyshev reference) and the deal.II radial finite-element solve "
        "(continuum/findings.json).</p>\n" +
          findings_rows_table(summary.contains("continuum") ? summary.at("continuum") : json::array()));
    }

    std::string run_section(const SceneReport &report)
    {
      const json                           &timing = object_at(report.summary, "timing");
      std::vector<std::vector<std::string>> rows;
      for (const auto &[key, value] : timing.items())
        if (value.is_number())
          rows.push_back({"<code>" + html_escape(key) + "</code>", number_cell(value.get<double>(), 4)});
      return section(
        "run", "Run: timings, parameters, versions",
        "<h3>Timings (wall-clock seconds)</h3>\n" + html_table({"stage", "seconds"}, rows) +
          "<details>\n<summary>Parameters used (used.prm)</summary>\n<pre>" +
          html_escape(report.used_prm) + "</pre>\n</details>\n" +
          "<h3>Versions</h3>\n<pre>" + html_escape(report.version) + "</pre>\n");
    }
  } // namespace

  namespace
  {
    // Who wrote the DEM files the verdict judges (summary.json's dem_engine,
    // from dem/run.json: docs/dem-contract.md); nothing for a summary
    // written before the key.
    std::string dem_engine_line(const json &summary)
    {
      if (!summary.contains("dem_engine") || !summary["dem_engine"].is_object())
        return "";
      const json &engine = summary["dem_engine"];
      const std::string version = text_at(engine, "version", "");
      return "<p>DEM files written by <b>" + html_escape(text_at(engine, "name", "unknown")) + "</b>" +
             (version.empty() ? std::string() : " " + html_escape(version)) + " (DEM contract " +
             (engine.contains("dem_contract") ? engine["dem_contract"].dump() : std::string("?")) + "), " +
             (text_at(engine, "method", "dynamic") == "quasi-static" ?
                std::string("by the <b>quasi-static</b> method: the bonded network in static equilibrium at "
                            "each load, breaks located on the yield surface one event at a time (no inertia, "
                            "no damping; broken bonds repel without friction)") :
                std::string("by the <b>dynamic</b> method: explicit DEM (velocity-Verlet, viscous damping)")) +
             ".</p>\n";
    }

    // The page's header: scene, verdict, what the scene is (HTML), the units,
    // and a table of contents (HTML, may be empty).
    std::string page_header(const SceneReport &report, const std::string &what,
                            const std::string &contents)
    {
      const std::string verdict = text_at(report.summary, "verdict", "unknown");
      return "<header>\n<h1>swellcheck: " + html_escape(report.scene) + "</h1>\n<p>Verdict: " +
             verdict_badge(verdict == "pass", verdict) + ". " + what +
             " (El Youssoufi, Delenne &amp; Radjai, Phys. Rev. E 71, 051307, 2005).</p>\n"
             "<p class=\"note\">Units: dimensionless throughout, D<sub>min</sub> = 1 (smallest "
             "diameter), particle density 1, E<sub>n</sub> = 1 (normal stiffness); compression "
             "positive.</p>\n" +
             dem_engine_line(report.summary) + contents + "</header>\n";
    }

    // The uniform and single-particle scenes, and a gradient scene whose
    // comparison stopped: their force picture and checks.
    std::string field_scene_report_html(const SceneReport &report)
    {
      const json        &summary = report.summary;
      const std::string  field   = text_at(summary, "field");
      const SceneFigures &f      = report.figures;
      const bool single = field == "single-particle";
      const bool stopped = !comparison_completed(summary);
      const std::string caption =
        "Normal contact forces at t = " + format_number(f.forces_time) +
        ", the final state: tensile contacts (f<sub>n</sub> &lt; 0, compression positive) in red, "
        "compressive ones in blue, the line width proportional to |f<sub>n</sub>| (the widest, " +
        format_number(largest_force_line_width) + " px, is |f<sub>n</sub>| = " +
        format_number(f.largest_normal_force) + ", E<sub>n</sub> = 1). " +
        (stopped ? "The comparison with the continuum could not be completed: " +
                     html_escape(text_at(object_at(summary, "analysis"), "reason", "")) +
                     " The check compare.analysis fails with this reason."
         : single ? std::string("The neighbourhood of the one swelling particle (paper Fig. 2): it pushes its "
                  "neighbours apart, so the contacts along the radii from it are compressive and "
                  "the ring of contacts around it is in tension (hoop), decaying with the distance.")
                : std::string("Every particle swells at one rate, a homothety: the contact actions stay at the "
                  "small dynamic lag of the start-up, with no pattern growing with time."));
      const std::string header =
        page_header(report, "The bonded-disk sample under the " + html_escape(field) + " swelling field", "");
      return with_snapshot_slider_style(
        html_page("swellcheck report: " + report.scene,
                  header + checks_section(summary) + engines_section(report) + sample_section(report) +
                    over_time_section(report) +
                    section("forces", stopped  ? "The final state (the comparison stopped)"
                                      : single ? "Single-particle swelling (paper Fig. 2)"
                                               : "Uniform swelling: a homothety",
                            figure("fig-forces", f.forces_svg, caption)) +
                    run_section(report)));
    }
  } // namespace

  bool comparison_completed(const json &summary)
  {
    return !(summary.contains("analysis") && summary.at("analysis").is_object() &&
             !summary.at("analysis").value("completed", true));
  }

  std::string reproduction_table_html(const json &claims)
  {
    std::vector<std::vector<std::string>> rows;
    if (claims.is_array())
      for (const auto &claim : claims)
        {
          const bool  reproduced = text_at(claim, "status", "") == "reproduced";
          const json &interval   = claim.contains("interval") ? claim.at("interval") : json::array();
          const auto  bound      = [&](const std::size_t k) {
            return interval.is_array() && interval.size() > k && interval[k].is_number()
                     ? format_number(interval[k].get<double>())
                     : std::string("—");
          };
          rows.push_back({html_escape(text_at(claim, "claim", "")),
                          number_cell(number_at(claim, "paper")), number_cell(number_at(claim, "value")),
                          "<td>[" + bound(0) + ", " + bound(1) + "]</td>",
                          verdict_badge(reproduced, reproduced ? "reproduced" : "not reproduced"),
                          html_escape(text_at(claim, "interval_from", "")) + "<br>" +
                            html_escape(text_at(claim, "reason", ""))});
        }
    return html_table({"claim", "paper", "this run", "interval", "status", "interval from; reason"}, rows,
                      "reproduction");
  }

  std::string scene_report_html(const SceneReport &report)
  {
    if (text_at(report.summary, "field", "gradient") != "gradient" || !comparison_completed(report.summary))
      return field_scene_report_html(report);
    const json       &summary = report.summary;
    const std::string header  = page_header(
      report,
      "A bonded-disk DEM sample swelling or shrinking with a radial gradient, against an "
      "elastic continuum",
      "<nav><ul>\n"
      "<li><a href=\"#checks\">Verdict and checks</a></li>\n" +
        std::string(report.engines.is_object() ? "<li><a href=\"#engines\">Side by side: the two engines</a></li>\n"
                                               : "") +
        "<li><a href=\"#reproduction\">The paper's numbers</a></li>\n"
      "<li><a href=\"#sample\">The sample</a></li>\n"
      "<li><a href=\"#forces\">Normal forces before failure</a></li>\n"
      "<li><a href=\"#over-time\">The run over time</a></li>\n"
      "<li><a href=\"#profiles\">Stress profiles</a></li>\n"
      "<li><a href=\"#growth\">Radius and growth of the tension</a></li>\n"
      "<li><a href=\"#crack\">The crack pattern</a></li>\n"
      "<li><a href=\"#strength\">Tensile strength</a></li>\n"
      "<li><a href=\"#moduli\">Elastic modulus</a></li>\n"
      "<li><a href=\"#continuum\">Continuum findings</a></li>\n"
      "<li><a href=\"#run\">Timings, parameters, versions</a></li>\n"
      "</ul></nav>\n");
    return with_snapshot_slider_style(
      html_page("swellcheck report: " + report.scene,
                header + checks_section(summary) + engines_section(report) + reproduction_section(summary) +
                  sample_section(report) + forces_section(report) + over_time_section(report) +
                  profiles_section(report) + growth_section(report) + crack_section(report) +
                  strength_section(summary) + moduli_section(summary) + continuum_section(summary) +
                  run_section(report)));
  }
} // namespace swellcheck::reports
