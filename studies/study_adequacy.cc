// `swellcheck study adequacy` ("model no more than a scene needs"): each
// paper scene with each part of the model that the paper says does not
// matter switched off or varied, and the change of every checked quantity
// against its tolerance. Each variant is a study member (study_runs.h) in
// DIR/study/adequacy/runs/; the table, chart and page in DIR/study/adequacy/.
#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "rundir/run_directory.h"
#include "pipeline/scene.h"
#include "studies/studies.h"
#include "studies/study_runs.h"

#include <cmath>
#include <map>
#include <ostream>

namespace swellcheck::studies
{
  namespace
  {
    struct Variant
    {
      std::string name, what, overrides; ///< overrides: PRM text over the scene
      std::string part; ///< the part of the model the variant takes away or changes
    };

    const std::vector<Variant> &variants()
    {
      static const std::vector<Variant> list = {
        {"baseline", "the scene as it is", "", ""},
        {"no-shear-bending-yield", "f_t^y and M^y 1000 times larger: only f_n^y can break a bond",
         "subsection Contact\n  set tangential yield force = 1\n  set yield moment = 1\nend\n",
         "the shear and bending terms of the yield function (f_t^y, M^y)"},
        {"no-rotational-spring", "E_gamma = 0: no bending stiffness in the bonds",
         "subsection Contact\n  set rotational stiffness = 0\nend\n",
         "the bonds' rotational spring E_gamma"},
        {"no-friction", "mu = 0 for broken bonds and unbonded contacts",
         "subsection Contact\n  set friction = 0\nend\n", "friction (mu)"},
        {"mass-follows-diameter",
         "mass and inertia follow the diameter (the scenes' default keeps them fixed)",
         "subsection Loading\n  set mass follows diameter = true\nend\n",
         "mass and inertia following the diameter"},
        {"damping-0.3", "contact damping ratio 0.3 instead of 0.1",
         "subsection Contact\n  set damping ratio = 0.3\nend\n",
         "the value of the contact damping (0.1 or 0.3)"},
      };
      return list;
    }

    struct Result
    {
      bool                          pass = false;
      double                        dem_cost = NAN; ///< DEM wall seconds per unit of simulated time
      std::string                   failure;
      std::map<std::string, double> values, tolerances;
    };


    // One scene: its variants run, the change table written, the worst
    // change of each variant returned (variant -> largest |change| / tolerance).
    std::map<std::string, double> study_scene(const std::filesystem::path &dir,
                                              const std::string &scene, rundir::CsvWriter &csv,
                                              std::vector<std::vector<std::string>> &rows,
                                              std::vector<Result> &results, std::ostream &log)
    {
      const auto base = dir / (scene + "-base.prm");
      write_study_base(base, scene, "subsection Output\n  set write vtu = false\nend\n");
      const auto &vs = variants();
      for (std::size_t k = 0; k < vs.size(); ++k)
        {
          const StudyMember m = run_study_member(base, vs[k].overrides, dir / "runs", scene + "-" + vs[k].name);
          Result r;
          r.pass       = m.pass;
          if (m.failure.empty())
            {
              // Per unit of simulated time: the variants stop at different
              // times (Integration/end condition), their cost per step and
              // their time step are what a default changes.
              const auto run = nlohmann::json::parse(rundir::read_text_file(m.directory / "dem" / "run.json"));
              r.dem_cost     = run.at("wall_s").get<double>() / run.at("end_time").get<double>();
            }
          r.failure    = m.failure;
          if (m.summary.contains("checks"))
            for (const auto &c : m.summary.at("checks"))
              if (c.value("applicable", true) && c.at("value").is_number() && c.at("tolerance").is_number())
              {
                r.values[c.at("name")]     = c.at("value").get<double>();
                r.tolerances[c.at("name")] = c.at("tolerance").get<double>();
              }
          if (m.summary.contains("fit"))
            r.values["fit.E"] = m.summary.at("fit").at("E").get<double>();
          results.push_back(r);
          log << "  [" << scene << " " << k + 1 << "/" << vs.size() << "] " << vs[k].name << ": "
              << (m.failure.empty() ? (r.pass ? "checks pass" : "a check FAILS") : "stopped: " + m.failure)
              << '\n';
        }
      const Result &baseline = results[results.size() - vs.size()];
      std::map<std::string, double> worst;
      for (const auto &[check, base_value] : baseline.values)
        {
          std::vector<std::string> row = {reports::html_escape(scene), reports::html_escape(check)};
          for (std::size_t k = 1; k < vs.size(); ++k)
            {
              const Result &result = results[results.size() - vs.size() + k];
              const auto    found  = result.values.find(check);
              const double  value  = found == result.values.end() ? NAN : found->second;
              const double  tol    = baseline.tolerances.count(check) ? baseline.tolerances.at(check) : NAN;
              // fit.E has no tolerance of its own: its change is relative.
              const bool   has_tolerance = std::isfinite(tol) && tol > 0.0;
              const double change = has_tolerance ? std::abs(value - base_value) / tol
                                                  : std::abs(value / base_value - 1.0);
              csv.row({scene, vs[k].name, check, base_value, value, has_tolerance ? tol : 0.0, change});
              row.push_back(study_number(value) + " (" + study_number(change) + ")");
              if (has_tolerance)
                worst[vs[k].name] = std::max(worst[vs[k].name], std::isfinite(change) ? change : 1e9);
            }
          rows.push_back(row);
        }
      return worst;
    }
  } // namespace

  int run_adequacy_study(const std::filesystem::path &out, std::ostream &log,
                         const std::vector<std::string> &scenes)
  {
    const auto  dir = out / "study" / "adequacy";
    const auto &vs  = variants();
    log << "study adequacy: " << vs.size() << " variants of " << scenes.size() << " scene(s)\n";
    const rundir::RunDirectory study(out / "study", "adequacy");
    std::vector<std::string> header = {"scene", "check"};
    for (std::size_t k = 1; k < vs.size(); ++k)
      header.push_back(reports::html_escape(vs[k].name));
    std::vector<std::vector<std::string>>        rows;
    std::vector<Result>                          results;
    std::map<std::string, std::map<std::string, double>> worst; // scene -> variant -> worst
    study.write("adequacy.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"scene", "variant", "check", "baseline", "value", "tolerance",
                        "change_over_tolerance"});
      for (const auto &scene : scenes)
        worst[scene] = study_scene(dir, scene, csv, rows, results, log);
    });

    // What each scene needs: a part matters when switching it changes a
    // check by half its tolerance or more, or makes one fail.
    std::string conclusion, needs_all;
    std::size_t index = 0;
    for (const auto &scene : scenes)
      {
        std::string   needs, not_needed, savings;
        const Result &baseline = results[index * vs.size()];
        for (std::size_t k = 1; k < vs.size(); ++k)
          {
            const Result &r     = results[index * vs.size() + k];
            const double  saved = 1.0 - r.dem_cost / baseline.dem_cost;
            const double  w     = worst[scene][vs[k].name];
            const bool    needed = w >= 0.5 || !r.pass;
            std::string  &list   = needed ? needs : not_needed;
            list += (list.empty() ? "" : "; ") + vs[k].part + " (" + vs[k].name + ": " + study_number(w) +
                    " of a tolerance" + (r.pass ? "" : ", a check fails") + ")";
            if (!needed)
              savings += (savings.empty() ? "" : ", ") + vs[k].name + " " +
                         study_number(100.0 * saved) + "%";
          }
        conclusion += scene + " needs " + (needs.empty() ? "none of these parts" : needs) +
                      "; it does not need " + (not_needed.empty() ? "any other" : not_needed) +
                      ". What the variants it does not need save in DEM wall time per unit of "
                      "simulated time (negative: they cost more; single runs, noisy on a shared "
                      "machine): " +
                      (savings.empty() ? "nothing" : savings) + " (baseline " +
                      study_number(1e3 * baseline.dem_cost) + " ms per unit time). ";
        ++index;
      }

    // The chart: per variant and scene, the largest change over tolerance.
    reports::GnuplotChart chart;
    std::string  data = "variant";
    for (const auto &scene : scenes)
      data += " " + scene;
    data += "\n";
    for (std::size_t k = 1; k < vs.size(); ++k)
      {
        data += vs[k].name;
        for (const auto &scene : scenes)
          data += " " + study_number(std::max(worst[scene][vs[k].name], 1e-4));
        data += "\n";
      }
    chart.data["worst.dat"] = data;
    std::string plot;
    for (std::size_t c = 0; c < scenes.size(); ++c)
      plot += (plot.empty() ? "plot " : ", ") + std::string("'worst.dat' using ") + std::to_string(c + 2) +
              (c == 0 ? ":xtic(1)" : "") + " title columnheader(" + std::to_string(c + 2) + ")";
    chart.script = "set style data histograms\nset style fill solid 0.8\nset logscale y\n"
                   "set yrange [1e-4:*]\nset ylabel 'largest change of a check / its tolerance'\n"
                   "set xtics rotate by -20 noenhanced\nset key outside below noenhanced\nset grid y\n"
                   "set arrow from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 2\n" + plot + "\n";
    const std::string caption =
      "Bars above the dashed line (half a tolerance) mark the parts a scene needs. " + conclusion;
    // The defaults the built-in scenes use for these parts, read from the
    // scenes themselves, and why.
    std::string defaults;
    for (const auto &scene : scenes)
      {
        const pipeline::Scene s = pipeline::Scene::load(scene);
        defaults += scene + ": f_t^y = " + s.get("Contact", "tangential yield force") +
                    ", M^y = " + s.get("Contact", "yield moment") + ", E_gamma = " +
                    s.get("Contact", "rotational stiffness") + ", mu = " + s.get("Contact", "friction") +
                    ", damping ratio = " + s.get("Contact", "damping ratio") +
                    ", mass follows diameter = " + s.get("Loading", "mass follows diameter") + ". ";
      }
    // The extra DEM cost of a variant per scene, in percent of the baseline's.
    const auto extra_cost = [&](const std::string &variant) {
      std::string text;
      for (std::size_t s = 0; s < scenes.size(); ++s)
        for (std::size_t k = 1; k < vs.size(); ++k)
          if (vs[k].name == variant)
            text += (text.empty() ? "" : ", ") + scenes[s] + " " +
                    study_number(100.0 * (results[s * vs.size() + k].dem_cost /
                                      results[s * vs.size()].dem_cost -
                                    1.0)) +
                    "%";
      return text;
    };
    defaults += "Mass following the diameter is off by default because no scene needs it; its "
                "cost is not why (following it changed the DEM cost by " +
                extra_cost("mass-follows-diameter") +
                ", single runs whose wall time varies by tens of percent when the machine is "
                "shared). The lower damping (0.1) is the default: 0.3 changes no check and changes "
                "the cost by " +
                extra_cost("damping-0.3") +
                " (a smaller critical step: that difference is real). f_t^y, M^y and mu keep the "
                "paper's values: no scene needs them, and leaving them out changes no work the DEM "
                "does per step. E_gamma is kept for both paper scenes: shrinkage needs it, and the "
                "two scenes share one model and one sample.";
    const std::string body =
      "<h1>Adequacy: what each scene needs</h1><p>Each scene with each part of the model switched "
      "off or varied; each cell is the check's value and, in brackets, its change from the "
      "baseline over its tolerance (fit.E: relative change).</p><figure>" +
      reports::svg_for_html(reports::render_chart_svg(chart), "ad") + "<figcaption>" + reports::html_escape(caption) +
      "</figcaption></figure><h2>The built-in scenes' defaults</h2><p>" + reports::html_escape(defaults) +
      "</p>" + reports::html_table(header, rows);
    study.write_text("index.html", reports::html_page("swellcheck study: adequacy", body));
    log << "study adequacy: " << conclusion << "\n  wrote " << study.path("index.html").string() << '\n';
    return rundir::exit_status::success;
  }
} // namespace swellcheck::studies
