#include "reports/run_index.h"

#include "rundir/check_json.h"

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
    std::string scene_name(const std::filesystem::path &scene_directory)
    {
      auto path = std::filesystem::absolute(scene_directory).lexically_normal();
      if (path.filename().empty())
        path = path.parent_path();
      return path.filename().string();
    }
  } // namespace

  namespace
  {
    nlohmann::json read_summary_if_there(const std::filesystem::path &path)
    {
      if (!std::filesystem::is_regular_file(path))
        return nullptr;
      try
        {
          return nlohmann::json::parse(rundir::read_text_file(path));
        }
      catch (const nlohmann::json::exception &error)
        {
          throw rundir::InputError(path.string() + ": not valid JSON: " + error.what());
        }
    }
  } // namespace

  SceneChecks read_scene_checks(const std::filesystem::path &scene_directory)
  {
    SceneChecks          result{scene_name(scene_directory), {}};
    const auto           path    = scene_directory / "summary.json";
    const nlohmann::json summary = read_summary_if_there(path);
    if (summary.is_null())
      return result;
    if (!summary.contains("checks") || !summary.at("checks").is_array())
      throw rundir::InputError(path.string() + ": expected an array 'checks'");
    result.second = rundir::checks_from_json(summary.at("checks"), path.string());
    return result;
  }

  SceneClaims read_scene_claims(const std::filesystem::path &scene_directory)
  {
    const auto           path    = scene_directory / "summary.json";
    const nlohmann::json summary = read_summary_if_there(path);
    if (summary.is_null())
      return {scene_name(scene_directory), {}};
    return {scene_name(scene_directory), rundir::claims_from_json(summary, path.string())};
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
           s.claims ? "<td class=\"number\">" + std::to_string(s.reproduced) + " of " +
                        std::to_string(s.claims) + "</td>"
                    : "<td>—</td>",
           s.has_report ? "<a href=\"" + name + "/report/index.html\">report</a>" : "no report"});
      }
    const std::string body =
      "<h1>swellcheck: verification</h1>\n<p>Overall: " +
      verdict_badge(all_pass, all_pass ? "every scene passed" : "not every scene passed") +
      "</p>\n" +
      html_table({"scene", "verdict", "checks", "failed", "the paper's numbers reproduced", "report"}, rows) +
      "<p class=\"note\">The verdict is the verification checks'; the paper's reported numbers "
      "(each scene report's reproduction table) do not decide it. Every check and claim of every "
      "scene as JUnit XML: <a href=\"checks.xml\">checks.xml</a>. "
      "swellcheck " + html_escape(rundir::version_line()) + ".</p>\n";
    return html_page("swellcheck: verification", body);
  }

  void write_run_index(const std::filesystem::path              &dir,
                       const std::vector<std::filesystem::path> &scene_directories)
  {
    std::vector<SceneEntry>  entries;
    std::vector<SceneChecks> all_checks;
    std::vector<SceneClaims> all_claims;
    for (const auto &scene_directory : scene_directories)
      {
        SceneChecks checks = read_scene_checks(scene_directory);
        SceneEntry  entry;
        entry.scene       = checks.first;
        entry.has_summary = std::filesystem::is_regular_file(scene_directory / "summary.json");
        if (entry.has_summary)
          entry.verdict =
            nlohmann::json::parse(rundir::read_text_file(scene_directory / "summary.json")).value("verdict", "unknown");
        for (const auto &c : checks.second)
          {
            entry.checks += c.applicable;
            entry.failed_checks += !c.pass && !c.advisory && c.applicable;
          }
        SceneClaims claims = read_scene_claims(scene_directory);
        entry.claims       = claims.second.size();
        for (const auto &c : claims.second)
          entry.reproduced += c.reproduced;
        entry.has_report = std::filesystem::is_regular_file(scene_directory / "report/index.html");
        entries.push_back(entry);
        // A scene without a verdict is a failure in checks.xml, never an
        // empty suite that CI shows green.
        if (!entry.has_summary)
          checks.second.push_back(compare::failed_check(
            "summary.json", "the scene's verdict", "missing: the run did not finish (incomplete run)"));
        all_checks.push_back(std::move(checks));
        all_claims.push_back(std::move(claims));
      }
    rundir::write_file_atomically(dir / "index.html",
                          [&](std::ostream &out) { out << run_index_html(entries); });
    rundir::write_file_atomically(dir / "checks.xml",
                          [&](std::ostream &out) { write_junit_report(out, all_checks, all_claims); });
  }
} // namespace swellcheck::reports
