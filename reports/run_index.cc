#include "reports/run_index.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "reports/html_page.h"
#include "rundir/run_directory.h"
#include "rundir/version.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace swellcheck::reports
{
  namespace
  {
    compare::ToleranceKind tolerance_kind(const std::string &text, const std::string &where)
    {
      for (const auto kind : {compare::ToleranceKind::absolute, compare::ToleranceKind::relative,
                              compare::ToleranceKind::at_most, compare::ToleranceKind::at_least})
        if (compare::to_string(kind) == text)
          return kind;
      throw rundir::InputError(where + ": unknown tolerance kind '" + text + "'");
    }

    std::string scene_name(const std::filesystem::path &scene_directory)
    {
      auto path = std::filesystem::absolute(scene_directory).lexically_normal();
      if (path.filename().empty())
        path = path.parent_path();
      return path.filename().string();
    }
  } // namespace

  SceneChecks read_scene_checks(const std::filesystem::path &scene_directory)
  {
    SceneChecks result{scene_name(scene_directory), {}};
    const auto  path = scene_directory / "summary.json";
    if (!std::filesystem::is_regular_file(path))
      return result;
    try
      {
        const auto summary = nlohmann::json::parse(rundir::read_text_file(path));
        for (const auto &c : summary.at("checks"))
          {
            compare::Check check;
            check.name      = c.at("name").get<std::string>();
            check.value     = c.at("value").is_number() ? c.at("value").get<double>() : NAN;
            check.reference = c.at("reference").is_number() ? c.at("reference").get<double>() : NAN;
            check.tolerance = c.at("tolerance").is_number() ? c.at("tolerance").get<double>() : NAN;
            check.kind      = tolerance_kind(c.at("kind").get<std::string>(), path.string());
            check.pass      = c.at("pass").get<bool>();
            check.note      = c.value("note", "");
            check.advisory  = c.value("advisory", false);
            result.second.push_back(check);
          }
      }
    catch (const nlohmann::json::exception &error)
      {
        throw rundir::InputError(path.string() + ": expected checks [{name, value, reference, tolerance, "
                                         "kind, pass, note}]: " + error.what());
      }
    return result;
  }

  std::string run_index_html(const std::vector<SceneEntry> &scenes)
  {
    std::vector<std::vector<std::string>> rows;
    bool                                  all_pass = !scenes.empty();
    for (const auto &s : scenes)
      {
        const bool        pass = s.has_summary && s.verdict == "pass";
        all_pass              = all_pass && pass;
        const std::string name = html_escape(s.scene);
        rows.push_back(
          {s.has_report ? "<a href=\"" + name + "/report/index.html\">" + name + "</a>" : name,
           s.has_summary ? verdict_badge(pass, s.verdict) : "no summary.json (incomplete run)",
           "<td class=\"number\">" + std::to_string(s.checks) + "</td>",
           "<td class=\"number\">" + std::to_string(s.failed_checks) + "</td>",
           s.has_report ? "<a href=\"" + name + "/report/index.html\">report</a>" : "no report"});
      }
    const std::string body =
      "<h1>swellcheck: verification</h1>\n<p>Overall: " +
      verdict_badge(all_pass, all_pass ? "every scene passed" : "not every scene passed") +
      "</p>\n" +
      html_table({"scene", "verdict", "checks", "failed", "report"}, rows) +
      "<p class=\"note\">Every check of every scene as JUnit XML: <a href=\"checks.xml\">checks.xml</a>. "
      "swellcheck " + html_escape(rundir::version_line()) + ".</p>\n";
    return html_page("swellcheck: verification", body);
  }

  void write_run_index(const std::filesystem::path              &dir,
                       const std::vector<std::filesystem::path> &scene_directories)
  {
    std::vector<SceneEntry>  entries;
    std::vector<SceneChecks> all_checks;
    for (const auto &scene_directory : scene_directories)
      {
        SceneChecks checks = read_scene_checks(scene_directory);
        SceneEntry  entry;
        entry.scene       = checks.first;
        entry.has_summary = std::filesystem::is_regular_file(scene_directory / "summary.json");
        if (entry.has_summary)
          entry.verdict =
            nlohmann::json::parse(rundir::read_text_file(scene_directory / "summary.json")).value("verdict", "unknown");
        entry.checks = checks.second.size();
        for (const auto &c : checks.second)
          entry.failed_checks += !c.pass && !c.advisory;
        entry.has_report = std::filesystem::is_regular_file(scene_directory / "report/index.html");
        entries.push_back(entry);
        all_checks.push_back(std::move(checks));
      }
    rundir::write_file_atomically(dir / "index.html",
                          [&](std::ostream &out) { out << run_index_html(entries); });
    rundir::write_file_atomically(dir / "checks.xml",
                          [&](std::ostream &out) { write_junit_report(out, all_checks); });
  }
} // namespace swellcheck::reports
