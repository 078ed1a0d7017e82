// The HTML report of a whole small run: `verify small-swelling` (a few
// seconds) writes DIR/small-swelling/report/index.html, DIR/index.html and
// DIR/checks.xml. One test case, so that the run is made once.
#include "rundir/csv_reader.h"
#include "rundir/errors.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <regex>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  namespace
  {
    std::size_t count(const std::string &text, const std::string &what)
    {
      std::size_t n = 0;
      for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
      return n;
    }

    // Well-formed XML: every element closed in order, attributes quoted.
    // Returns "" or what is wrong. (Enough for checks.xml: no CDATA, no
    // comments, no DTD.)
    std::string xml_problem(const std::string &xml)
    {
      std::vector<std::string> open;
      std::size_t              at = 0;
      while ((at = xml.find('<', at)) != std::string::npos)
        {
          const std::size_t end = xml.find('>', at);
          if (end == std::string::npos)
            return "unclosed tag at " + std::to_string(at);
          const std::string tag = xml.substr(at + 1, end - at - 1);
          at                    = end + 1;
          if (tag.empty())
            return "empty tag";
          if (tag[0] == '?')
            continue;
          if (count(tag, "\"") % 2 != 0)
            return "unbalanced quotes in <" + tag + ">";
          if (tag[0] == '/')
            {
              if (open.empty() || open.back() != tag.substr(1))
                return "</" + tag.substr(1) + "> does not close <" + (open.empty() ? "" : open.back()) + ">";
              open.pop_back();
              continue;
            }
          if (tag.back() == '/')
            continue;
          open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
        }
      return open.empty() ? "" : "<" + open.back() + "> never closed";
    }

    // The attribute value of `name` in the first tag matching `tag_start`.
    std::string attribute(const std::string &xml, const std::string &tag_start, const std::string &name)
    {
      const auto tag = xml.find(tag_start);
      if (tag == std::string::npos)
        return "";
      const auto at = xml.find(name + "=\"", tag);
      if (at == std::string::npos || at > xml.find('>', tag))
        return "";
      const auto start = at + name.size() + 2;
      return xml.substr(start, xml.find('"', start) - start);
    }
  } // namespace

  TEST(Report, SingleParticleReportShowsThePapersFigure2)
  {
    // The single-particle scene (part of the default verify): its page has
    // the checks, the sample and the forces around the swelling disk.
    const ScratchDirectory scratch;
    const auto result = run_swellcheck({"verify", "single-particle", "--out", scratch.path().string()});
    ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
    const std::string html = read_file(scratch / "single-particle" / "report" / "index.html");
    for (const auto *id : {"checks", "sample", "forces", "run"})
      EXPECT_NE(html.find("<section id=\"" + std::string(id) + "\">"), std::string::npos) << id;
    EXPECT_NE(html.find("Single-particle swelling (paper Fig. 2)"), std::string::npos);
    EXPECT_EQ(count(html, "<svg"), 2u);
    EXPECT_EQ(count(html, "<figcaption>"), 2u);
    const std::string forces = html.substr(html.find("<figure id=\"fig-forces\">"));
    // Drawn: the disks of the neighbourhood and the contact forces.
    EXPECT_GT(count(forces.substr(0, forces.find("</svg>")), "<path"), 20u);
    EXPECT_NE(read_file(scratch / "index.html").find("single-particle"), std::string::npos);
  }

  TEST(Report, SmallRunReportIsCompleteAndSelfContained)
  {
    const ScratchDirectory scratch;
    const auto result = run_swellcheck({"verify", "small-swelling", "--out", scratch.path().string()});
    // 0 or 1 (a check of the small sample may fail); never bad input or
    // a stage that is missing.
    ASSERT_TRUE(result.status == rundir::exit_status::success || result.status == rundir::exit_status::failure)
      << result.status << "\n" << result.err;
    const auto scene   = scratch / "small-swelling";
    const auto summary = nlohmann::json::parse(read_file(scene / "summary.json"));

    // The scene's report: every section, every figure, every check.
    const std::string html = read_file(scene / "report" / "index.html");
    ASSERT_FALSE(html.empty());
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    for (const auto *id : {"checks", "sample", "forces", "over-time", "profiles", "growth", "crack", "strength",
                           "moduli", "continuum", "run"})
      EXPECT_NE(html.find("<section id=\"" + std::string(id) + "\">"), std::string::npos) << id;
    // The run over time: a slider over every snapshot (dem/snapshots.csv's rows).
    const auto snapshot_rows = rundir::CsvTable::read(scene / "dem/snapshots.csv").rows();
    EXPECT_NE(html.find("id=\"run-slider\" min=\"0\" max=\"" + std::to_string(snapshot_rows - 1) + "\""),
              std::string::npos);
    for (const auto *figure : {"fig-sample", "fig-forces", "fig-profiles", "fig-radius", "fig-growth", "fig-crack"})
      EXPECT_NE(html.find("<figure id=\"" + std::string(figure) + "\">"), std::string::npos) << figure;
    EXPECT_EQ(count(html, "<figcaption>"), 6u);
    EXPECT_NE(html.find("<details>"), std::string::npos) << "used.prm in a <details>";
    EXPECT_NE(html.find("subsection Loading"), std::string::npos) << "used.prm's text";
    EXPECT_NE(html.find("deal.II"), std::string::npos) << "the versions";
    EXPECT_NE(html.find("dem_s"), std::string::npos) << "the timings";
    EXPECT_EQ(count(html, "<svg"), 6u);
    EXPECT_EQ(count(html, "</svg>"), 6u);
    for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
      {
        const std::string svg = html.substr(at, html.find("</svg>", at) - at);
        // A drawn figure holds many paths (disks, contacts, axes, glyphs); an
        // empty surface or plot holds a handful.
        EXPECT_GT(count(svg, "<path"), 20u) << svg.substr(0, 300);
      }
    // The checks table: one row per check of summary.json (and the header).
    const auto table = html.substr(html.find("<table class=\"checks\">"));
    EXPECT_EQ(count(table.substr(0, table.find("</table>")), "<tr>"), summary.at("checks").size() + 1);
    for (const auto &check : summary.at("checks"))
      EXPECT_NE(html.find(check.at("name").get<std::string>()), std::string::npos);

    // Self-contained: no src= but data: URIs, no href= but in-page anchors,
    // url() only to in-page ids, no style sheet or script from elsewhere.
    const std::regex reference(R"re((src|href)\s*=\s*["']([^"']*)["'])re");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), reference); it != std::sregex_iterator(); ++it)
      {
        const std::string value = (*it)[2];
        EXPECT_TRUE(value.rfind("#", 0) == 0 || value.rfind("data:", 0) == 0)
          << (*it)[0] << ": a reference to another file";
      }
    EXPECT_EQ(count(html, "url(") , count(html, "url(#"));
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("@import"), std::string::npos);

    // checks.xml: well formed, one testcase per check and per claim of the
    // reproduction table, the failures counted (checks that apply only),
    // not-applicable checks and claims not reproduced skipped.
    const std::string xml = read_file(scratch / "checks.xml");
    EXPECT_EQ(xml_problem(xml), "");
    std::size_t failed = 0, skipped = 0;
    for (const auto &check : summary.at("checks"))
      {
        const bool advisory   = check.value("advisory", false);
        const bool applicable = check.value("applicable", true);
        failed += !check.at("pass").get<bool>() && !advisory && applicable;
        skipped += !applicable || (!check.at("pass").get<bool>() && advisory);
      }
    const std::size_t claims = summary.at("reproduction").size();
    EXPECT_GT(claims, 0u);
    for (const auto &claim : summary.at("reproduction"))
      skipped += claim.at("status") != "reproduced";
    EXPECT_EQ(count(xml, "<testcase "), summary.at("checks").size() + claims);
    EXPECT_EQ(count(xml, "<failure "), failed);
    EXPECT_EQ(count(xml, "<skipped "), skipped);
    EXPECT_EQ(attribute(xml, "<testsuites", "tests"), std::to_string(summary.at("checks").size() + claims));
    EXPECT_EQ(attribute(xml, "<testsuites", "failures"), std::to_string(failed));
    EXPECT_EQ(attribute(xml, "<testsuite ", "name"), "small-swelling");
    EXPECT_NE(xml.find("<testsuite name=\"small-swelling reproduction\""), std::string::npos);

    // The run index links the scene's report and gives its verdict.
    const std::string index = read_file(scratch / "index.html");
    EXPECT_NE(index.find("href=\"small-swelling/report/index.html\""), std::string::npos) << index;
    EXPECT_NE(index.find(">" + summary.at("verdict").get<std::string>() + "<"), std::string::npos) << index;
    EXPECT_NE(index.find("href=\"checks.xml\""), std::string::npos);

    // `report DIR` again rewrites the same pages (the figures are drawn
    // from the files alone), up to the numbers cairo gives its surfaces,
    // which count on within one process.
    std::filesystem::remove(scratch / "index.html");
    std::filesystem::remove(scene / "report" / "index.html");
    const auto again = run_swellcheck({"report", scratch.path().string()});
    EXPECT_EQ(again.status, rundir::exit_status::success) << again.err;
    EXPECT_TRUE(std::filesystem::exists(scratch / "index.html"));
    const std::regex surface_id("surface[0-9]+");
    EXPECT_EQ(std::regex_replace(read_file(scene / "report" / "index.html"), surface_id, "surface"),
              std::regex_replace(html, surface_id, "surface"));
  }

  TEST(Report, OpensInHeadlessChromium)
  {
    const std::filesystem::path chromium = "/usr/bin/chromium";
    if (!std::filesystem::exists(chromium))
      GTEST_SKIP() << chromium << " is not installed: the report is not opened in a browser";
    // The run and its screenshot are kept (in the build tree) for a person
    // to look at: build/tests/reports/report-in-chromium/.
    const ScratchDirectory scratch;
    const std::filesystem::path kept =
      std::filesystem::path(SWELLCHECK_BINARY_DIR) / "tests/reports/report-in-chromium";
    std::filesystem::remove_all(kept);
    const auto result = run_swellcheck({"verify", "small-swelling", "--out", kept.string()});
    ASSERT_TRUE(result.status == rundir::exit_status::success || result.status == rundir::exit_status::failure)
      << result.err;
    const auto page = kept / "small-swelling" / "report" / "index.html";
    const auto png  = kept / "small-swelling" / "report" / "screenshot.png";
    // The flags Debian's chromium needs headless as root, offline.
    const std::string command =
      chromium.string() + " --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" + (scratch / "profile").string() + " --window-size=1100,4000 --screenshot=" +
      png.string() + " file://" + page.string() + " > " + (scratch / "chromium.log").string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << read_file(scratch / "chromium.log");
    ASSERT_TRUE(std::filesystem::exists(png)) << read_file(scratch / "chromium.log");
    // A blank page compresses to a few kB; the figures make it much larger.
    EXPECT_GT(std::filesystem::file_size(png), 50000u);
  }
} // namespace swellcheck::reports
