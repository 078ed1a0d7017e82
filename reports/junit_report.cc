#include "reports/junit_report.h"

#include "rundir/csv_writer.h"
#include "rundir/run_directory.h"

#include <ostream>

namespace swellcheck::reports
{
  std::string xml_escape(const std::string &text)
  {
    std::string out;
    for (const char c : text)
      switch (c)
        {
          case '&':
            out += "&amp;";
            break;
          case '<':
            out += "&lt;";
            break;
          case '>':
            out += "&gt;";
            break;
          case '"':
            out += "&quot;";
            break;
          case '\'':
            out += "&apos;";
            break;
          default:
            out += c;
        }
    return out;
  }

  void write_junit_report(std::ostream &out, const std::vector<SceneChecks> &scenes,
                          const std::vector<SceneClaims> &claims)
  {
    const auto failed  = [](const compare::Check &c) { return !c.pass && !c.advisory && c.applicable; };
    const auto skipped = [](const compare::Check &c) { return !c.applicable || (!c.pass && c.advisory); };
    std::size_t tests = 0, failures = 0, skips = 0;
    for (const auto &[scene, list] : claims)
      for (const auto &claim : list)
        {
          ++tests;
          skips += !claim.reproduced;
        }
    for (const auto &[scene, checks] : scenes)
      for (const auto &check : checks)
        {
          ++tests;
          failures += failed(check);
          skips += skipped(check);
        }
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << rundir::junit_suites_tag << " tests=\"" << tests << "\" failures=\"" << failures
        << "\" skipped=\"" << skips << "\">\n";
    for (const auto &[scene, checks] : scenes)
      {
        std::size_t scene_failures = 0, scene_skips = 0;
        for (const auto &check : checks)
          {
            scene_failures += failed(check);
            scene_skips += skipped(check);
          }
        out << "  <testsuite name=\"" << xml_escape(scene) << "\" tests=\"" << checks.size()
            << "\" failures=\"" << scene_failures << "\" skipped=\"" << scene_skips << "\">\n";
        for (const auto &check : checks)
          {
            const std::string reason = check.reason.empty() ? "" : ": " + check.reason;
            const std::string what = "value " + rundir::full_precision(check.value) + ", reference " +
                                     rundir::full_precision(check.reference) + ", tolerance " +
                                     rundir::full_precision(check.tolerance) + " (" +
                                     compare::to_string(check.kind) + ")";
            out << "    <testcase classname=\"" << xml_escape(scene) << "\" name=\""
                << xml_escape(check.name) << "\">\n";
            if (!check.applicable)
              out << "      <skipped message=\"" << xml_escape("not applicable" + reason)
                  << "\">" << xml_escape(check.note) << "</skipped>\n";
            else if (!check.pass && check.advisory)
              out << "      <skipped message=\"" << xml_escape("advisory, not in the verdict: " + what)
                  << "\">" << xml_escape(check.note) << "</skipped>\n";
            else if (!check.pass)
              out << "      <failure message=\"" << xml_escape(what + reason) << "\">"
                  << xml_escape(check.note) << "</failure>\n";
            else
              out << "      <system-out>" << xml_escape(what + ": " + check.note)
                  << "</system-out>\n";
            out << "    </testcase>\n";
          }
        out << "  </testsuite>\n";
      }
    for (const auto &[scene, list] : claims)
      {
        if (list.empty())
          continue;
        const std::string suite = scene + " reproduction";
        std::size_t       not_reproduced = 0;
        for (const auto &claim : list)
          not_reproduced += !claim.reproduced;
        out << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << list.size()
            << "\" failures=\"0\" skipped=\"" << not_reproduced << "\">\n";
        for (const auto &claim : list)
          {
            const std::string what = "paper " + rundir::full_precision(claim.paper) + ", this run " +
                                     rundir::full_precision(claim.value) + " in [" +
                                     rundir::full_precision(claim.low) + ", " +
                                     rundir::full_precision(claim.high) + "] (" + claim.interval_from + ")";
            out << "    <testcase classname=\"" << xml_escape(suite) << "\" name=\""
                << xml_escape(claim.claim) << "\">\n";
            if (claim.reproduced)
              out << "      <system-out>" << xml_escape("reproduced: " + what + ". " + claim.reason)
                  << "</system-out>\n";
            else
              out << "      <skipped message=\"" << xml_escape("not reproduced: " + what) << "\">"
                  << xml_escape(claim.reason) << "</skipped>\n";
            out << "    </testcase>\n";
          }
        out << "  </testsuite>\n";
      }
    out << "</testsuites>\n";
  }
} // namespace swellcheck::reports
