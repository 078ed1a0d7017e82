// `swellcheck study adequacy` ("model no more than a scene needs"): the
// paper's swelling scene with each part of the model that the paper says
// does not matter switched off or varied, and the change of every checked
// quantity against its tolerance. Each variant is a full run (dem, compare)
// in DIR/study/adequacy/runs/; the table and page in DIR/study/adequacy/.
#include "reports/csv_reader.h"
#include "reports/csv_writer.h"
#include "reports/errors.h"
#include "reports/html_page.h"
#include "reports/pipeline.h"
#include "reports/run_directory.h"
#include "reports/scene.h"
#include "reports/studies.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

namespace swellcheck::reports
{
  namespace
  {
    struct Variant
    {
      std::string name, what, overrides; ///< overrides: PRM text over the scene
    };

    struct Result
    {
      bool                          pass = false;
      std::map<std::string, double> values, tolerances;
    };

    std::string number(const double value)
    {
      return format_number(value, 3);
    }
  } // namespace

  int run_adequacy_study(const std::filesystem::path &out, std::ostream &log,
                         const std::string &scene_name)
  {
    const std::vector<Variant> variants = {
      {"baseline", "the scene as it is", ""},
      {"no-shear-bending-yield", "f_t^y and M^y 1000 times larger: only f_n^y can break a bond",
       "subsection Contact\n  set tangential yield force = 1\n  set yield moment = 1\nend\n"},
      {"no-rotational-spring", "E_gamma = 0: no bending stiffness in the bonds",
       "subsection Contact\n  set rotational stiffness = 0\nend\n"},
      {"no-friction", "mu = 0 for broken bonds and unbonded contacts",
       "subsection Contact\n  set friction = 0\nend\n"},
      {"fixed-mass", "mass and inertia do not follow the diameter",
       "subsection Loading\n  set mass follows diameter = false\nend\n"},
      {"damping-0.3", "contact damping ratio 0.3 instead of 0.1",
       "subsection Contact\n  set damping ratio = 0.3\nend\n"},
    };
    const auto runs = out / "study" / "adequacy" / "runs";
    log << "study adequacy: " << variants.size() << " variants of " << scene_name << '\n';
    std::vector<Result> results;
    for (std::size_t k = 0; k < variants.size(); ++k)
      {
        const auto &v     = variants[k];
        const auto  scene = runs / (v.name + ".prm");
        write_file_atomically(scene, [&](std::ostream &o) {
          o << "include " << (out / "study" / "adequacy" / "base.prm").string() << '\n' << v.overrides;
        });
        if (k == 0)
          write_file_atomically(out / "study" / "adequacy" / "base.prm", [&](std::ostream &o) {
            o << Scene::load(scene_name).used_prm()
              << "subsection Output\n  set write vtu = false\nend\n";
          });
        std::ostringstream quiet;
        const SceneRun     run = begin_scene_run(scene.string(), runs, quiet);
        run_dem_stage(run);
        Result r;
        r.pass             = run_compare_stage(run.directory.root(), quiet);
        const auto summary = nlohmann::json::parse(read_text_file(run.directory.path("summary.json")));
        for (const auto &c : summary.at("checks"))
          {
            r.values[c.at("name")]     = c.at("value").get<double>();
            r.tolerances[c.at("name")] = c.at("tolerance").get<double>();
          }
        r.values["fit.E"] = summary.at("fit").at("E").get<double>();
        results.push_back(r);
        log << "  [" << k + 1 << "/" << variants.size() << "] " << v.name << ": checks "
            << (r.pass ? "pass" : "FAIL") << '\n';
      }

    // The change of every checked quantity from the baseline, in units of
    // its tolerance: below 1/2 the part does not matter to that check.
    const auto &baseline = results.front();
    const RunDirectory study(out / "study", "adequacy");
    std::vector<std::string>             header = {"check"};
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 1; k < variants.size(); ++k)
      header.push_back(html_escape(variants[k].name));
    std::map<std::string, double> worst; // variant -> largest |change| / tolerance
    study.write("adequacy.csv", [&](std::ostream &o) {
      CsvWriter csv(o, {"variant", "check", "baseline", "value", "tolerance", "change_over_tolerance"});
      for (const auto &[check, base_value] : baseline.values)
        {
          std::vector<std::string> row = {html_escape(check)};
          for (std::size_t k = 1; k < variants.size(); ++k)
            {
              const auto   found = results[k].values.find(check);
              const double value = found == results[k].values.end() ? NAN : found->second;
              const double tol   = baseline.tolerances.count(check) ? baseline.tolerances.at(check) : NAN;
              // fit.E has no tolerance of its own: its change is relative.
              const double change = std::isfinite(tol) && tol > 0.0 ? std::abs(value - base_value) / tol
                                                                    : std::abs(value / base_value - 1.0);
              csv.row({variants[k].name, check, base_value, value, std::isfinite(tol) ? tol : 0.0, change});
              row.push_back(number(value) + " (" + number(change) + ")");
              if (std::isfinite(tol) && tol > 0.0)
                worst[variants[k].name] = std::max(worst[variants[k].name], std::isfinite(change) ? change : 1e9);
            }
          rows.push_back(row);
        }
    });
    std::string conclusion;
    for (std::size_t k = 1; k < variants.size(); ++k)
      {
        const double w = worst[variants[k].name];
        conclusion += variants[k].name + " (" + variants[k].what + "): " +
                      (w < 0.5 ? "does not matter, every check moves by less than half its tolerance"
                               : "matters, a check moves by " + number(w) + " of its tolerance") +
                      (results[k].pass ? "" : ", and a check fails") + ". ";
      }
    const std::string body =
      "<h1>Adequacy: what the scene needs</h1><p>" + html_escape(scene_name) +
      " with each part of the model switched off or varied; each cell is the check's value and, "
      "in brackets, its change from the baseline over its tolerance (fit.E: relative change). " +
      html_escape(conclusion) + "</p>" + html_table(header, rows);
    study.write_text("index.html", html_page("swellcheck study: adequacy", body));
    log << "study adequacy: " << conclusion << "\n  wrote " << study.path("index.html").string() << '\n';
    return exit_status::success;
  }
} // namespace swellcheck::reports
