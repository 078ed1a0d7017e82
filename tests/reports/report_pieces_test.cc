// The pieces of the HTML report, one at a time: gnuplot as a child process
// (its failures, a missing gnuplot), SVG made fit for inlining, the
// normalisation of the stress profiles, the checks read back from
// summary.json, and bad input.
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "reports/gnuplot_chart.h"
#include "reports/html_page.h"
#include "reports/lesson_page.h"
#include "reports/particle_pictures.h"
#include "reports/run_index.h"
#include "reports/stress_charts.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(GnuplotChart, DrawsAnSvgFromDataFiles)
  {
    GnuplotChart chart;
    chart.data["line.dat"] = "0 0\n1 2\n2 4\n";
    chart.script           = "set xlabel 'x'\nplot 'line.dat' using 1:2 with lines title 'a line'\n";
    const std::string svg  = render_chart_svg(chart);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("a line"), std::string::npos) << "the key names the data";
  }

  TEST(GnuplotChart, FailureCarriesGnuplotsMessage)
  {
    GnuplotChart chart;
    chart.script = "plot 'no-such-file.dat' using 1:2\n";
    try
      {
        render_chart_svg(chart);
        FAIL() << "a missing data file must fail";
      }
    catch (const GnuplotError &error)
      {
        const std::string message = error.what();
        EXPECT_NE(message.find("exit status"), std::string::npos) << message;
        EXPECT_NE(message.find("no-such-file.dat"), std::string::npos) << message;
      }
  }

  TEST(GnuplotChart, MissingGnuplotSaysWhatToInstall)
  {
    GnuplotChart chart;
    chart.script = "plot x\n";
    try
      {
        render_chart_svg(chart, "swellcheck-no-such-gnuplot");
        FAIL() << "a missing program must fail";
      }
    catch (const GnuplotError &error)
      {
        const std::string message = error.what();
        EXPECT_NE(message.find("swellcheck-no-such-gnuplot"), std::string::npos) << message;
        EXPECT_NE(message.find("gnuplot-nox"), std::string::npos) << message;
      }
  }

  TEST(HtmlPage, SvgForHtmlDropsThePrologAndPrefixesIds)
  {
    const std::string svg = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg viewBox=\"0 0 1 1\">"
                            "<defs><path id='gpPt1' d='M0,0'/><clipPath id=\"c1\"/></defs>"
                            "<use xlink:href='#gpPt1'/><use href=\"#c1\"/>"
                            "<g clip-path=\"url(#c1)\"/></svg>";
    const std::string out = svg_for_html(svg, "fig-a-");
    EXPECT_EQ(out.rfind("<svg", 0), 0u) << out;
    EXPECT_EQ(out.find("<?xml"), std::string::npos);
    EXPECT_EQ(out.find("DOCTYPE"), std::string::npos);
    EXPECT_NE(out.find("id='fig-a-gpPt1'"), std::string::npos) << out;
    EXPECT_NE(out.find("id=\"fig-a-c1\""), std::string::npos) << out;
    EXPECT_NE(out.find("xlink:href='#fig-a-gpPt1'"), std::string::npos) << out;
    EXPECT_NE(out.find("href=\"#fig-a-c1\""), std::string::npos) << out;
    EXPECT_NE(out.find("url(#fig-a-c1)"), std::string::npos) << out;
    EXPECT_EQ(html_escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
  }

  TEST(StressCharts, ProfilesAreNormalisedByTheRateExactMaximum)
  {
    // DEM at t = 10: sigma_max = E_independent x sigma_max_model_unit_E
    // = 2 x 0.5 = 1; the continuum's largest tension at t = 10 is 4 (the
    // hoop stress at the edge, compression positive).
    const rundir::CsvTable dem(
      "t,r_over_R,sigma_rr,sigma_tt,error_rr,error_tt,used_in_fit\n"
      "10,0.25,-0.5,-0.25,0.1,0.05,1\n"
      "10,0.75,3,6,0.2,0.3,1\n"
      "20,0.25,-7,-7,1,1,0\n",
      "profiles.csv");
    const rundir::CsvTable continuum("model,t,r_over_R,sigma_rr,sigma_tt\n"
                             "rate-exact,10,0,-2,-2\n"
                             "rate-exact,10,1,0,-4\n"
                             "paper,10,0,-8,-8\n"
                             "rate-exact,30,0,-9,-9\n",
                             "continuum.csv");
    const rundir::CsvTable growth("t,sigma_max_model_unit_E\n10,0.5\n20,1\n", "growth.csv");
    const ProfileChart chart = stress_profile_chart(dem, continuum, growth, 2.0);
    EXPECT_EQ(chart.fit_times, 1u) << "only used_in_fit rows";
    EXPECT_EQ(chart.continuum_time, 10.0) << "the continuum time nearest the fit times";
    EXPECT_EQ(chart.chart.data.at("dem-0.dat"), "0.25 -0.5 0.1 -0.25 0.05\n0.75 3 0.2 6 0.3\n");
    EXPECT_EQ(chart.chart.data.at("rate-exact.dat"), "0 -0.5 -0.5\n1 0 -1\n");
    EXPECT_EQ(chart.chart.data.at("paper.dat"), "0 -2 -2\n");
    EXPECT_EQ(largest_tension(continuum, "rate-exact", 30.0), 9.0);
    EXPECT_EQ(largest_tension(continuum, "paper", 30.0), 0.0) << "no rows: no tension";

    const rundir::CsvTable no_growth_row("t,sigma_max_model_unit_E\n20,1\n", "growth.csv");
    EXPECT_THROW(stress_profile_chart(dem, continuum, no_growth_row, 2.0), rundir::InputError);
  }

  TEST(ParticlePictures, DrawEveryDiskAndContactIntoOneSvg)
  {
    SnapshotPicture snapshot;
    snapshot.disks    = {{0, 0, 1}, {1, 0, 1}, {0.5, 0.9, 1.2}};
    snapshot.contacts = {{0, 0, 1, 0, -0.2, true}, {1, 0, 0.5, 0.9, 0.5, true}, {0, 0, 0.5, 0.9, 0.0, false}};
    EXPECT_EQ(largest_normal_force(snapshot), 0.5);
    for (const std::string &svg :
         {sample_picture_svg(snapshot), normal_force_picture_svg(snapshot),
          crack_picture_svg(snapshot, {{1.0, 0.5, 0.0, 0.1}, {2.0, 0.2, 0.4, 0.3}}),
          crack_picture_svg(snapshot, {})})
      {
        EXPECT_EQ(svg.find("<svg"), svg.find('<', svg.find("?>") + 2)) << "an SVG document";
        EXPECT_NE(svg.find("</svg>"), std::string::npos);
        EXPECT_NE(svg.find("<path"), std::string::npos);
      }
    // The force picture: one path per colour and width class: here the
    // tensile contact (width 4 x 0.2/0.5 = 1.6 px) and the compressive one
    // (4 px); the contact without force is not drawn.
    const std::string forces = normal_force_picture_svg(snapshot);
    EXPECT_NE(forces.find("stroke-width:1.6"), std::string::npos);
    EXPECT_NE(forces.find("stroke-width:4"), std::string::npos);
  }

  TEST(ParticlePictures, ALargeSampleIsOneEmbeddedImageInsideTheVectorFrame)
  {
    // 180 x 180 disks, each bonded to its right-hand neighbour: 64620
    // disks and contacts, past vector_picture_element_limit.
    SnapshotPicture snapshot;
    const int       side = 180;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        {
          snapshot.disks.push_back({double(i), double(j), 1.0});
          if (i + 1 < side)
            snapshot.contacts.push_back({double(i), double(j), double(i + 1), double(j), (i % 7) - 3.0, true});
        }
    ASSERT_GT(snapshot.disks.size() + snapshot.contacts.size(), vector_picture_element_limit);
    const auto count = [](const std::string &text, const std::string &what) {
      std::size_t n = 0;
      for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
      return n;
    };
    for (const std::string &svg :
         {sample_picture_svg(snapshot), normal_force_picture_svg(snapshot),
          crack_picture_svg(snapshot, {{1.0, 5.5, 3.0, 0.1}, {2.0, 90.0, 90.0, 0.3}})})
      {
        EXPECT_EQ(svg.find("<svg"), svg.find('<', svg.find("?>") + 2)) << "still an SVG document";
        EXPECT_EQ(count(svg, "data:image/png;base64,"), 1u) << "the particles as one PNG";
        EXPECT_LT(count(svg, "<path"), 200u) << "the frame, ticks and legend only";
        // As vector paths these pictures are 5.1 to 6.6 MB; the image's size
        // is bounded by its pixels, not the sample's size.
        EXPECT_LT(svg.size(), 3u << 20) << svg.size() << " bytes";
      }
    // Below the limit nothing is rasterised.
    snapshot.disks.resize(100);
    snapshot.contacts.resize(100);
    EXPECT_EQ(count(sample_picture_svg(snapshot), "data:image/png"), 0u);
  }

  TEST(LessonPage, ASliderOverItsBudgetKeepsTheFinalStateTheLastSnapshotBeforeTheBreakAndAnEvenSpread)
  {
    using V = std::vector<std::size_t>;
    EXPECT_EQ(snapshots_within_budget(41, 3, 20), (V{0, 20, 40}));
    EXPECT_EQ(snapshots_within_budget(41, 5, 13), (V{0, 10, 13, 20, 40}));
    EXPECT_EQ(snapshots_within_budget(41, 0, 7), (V{7, 40})) << "two at least";
    EXPECT_EQ(snapshots_within_budget(41, 2, 40), (V{0, 40}));
    EXPECT_EQ(snapshots_within_budget(4, 100, 1), (V{0, 1, 2, 3})) << "all when they fit";
    EXPECT_EQ(snapshots_within_budget(1, 3, 0), (V{0}));
    EXPECT_TRUE(snapshots_within_budget(0, 3, 0).empty());
    // The page's data number each kept snapshot by its row and give the total.
    LessonRun run;
    run.snapshots.resize(2);
    run.snapshot_numbers = {3, 9};
    run.snapshots_in_run = 10;
    const auto json      = nlohmann::json::parse(lesson_run_json(run));
    EXPECT_EQ(json.at("total"), 10);
    EXPECT_EQ(json.at("snapshots").at(1).at("n"), 9);
  }

  TEST(RunIndex, ChecksAreReadBackFromSummaryJson)
  {
    const ScratchDirectory scratch;
    std::filesystem::create_directories(scratch / "one");
    scratch.write("one/summary.json",
                  R"({"verdict": "fail", "checks": [
                       {"name": "a", "value": 1, "reference": 1, "tolerance": 0.1, "kind": "relative", "pass": true, "note": "n"},
                       {"name": "b<&>", "value": 3, "reference": 1, "tolerance": 0.5, "kind": "at most", "pass": false, "note": ""}]})");
    const SceneChecks checks = read_scene_checks(scratch / "one");
    EXPECT_EQ(checks.first, "one");
    ASSERT_EQ(checks.second.size(), 2u);
    EXPECT_EQ(checks.second[1].kind, compare::ToleranceKind::at_most);
    EXPECT_FALSE(checks.second[1].pass);

    write_run_index(scratch.path(), {scratch / "one"});
    const std::string xml = read_file(scratch / "checks.xml");
    EXPECT_NE(xml.find("<testsuites name=\"swellcheck\" tests=\"2\" failures=\"1\" skipped=\"0\">"), std::string::npos) << xml;
    EXPECT_NE(xml.find("name=\"b&lt;&amp;&gt;\""), std::string::npos) << xml;
    const std::string html = read_file(scratch / "index.html");
    EXPECT_NE(html.find(">fail<"), std::string::npos) << html;
    EXPECT_EQ(html.find("one/report/index.html"), std::string::npos) << "no report, no link";

    // A scene without summary.json is a failure in checks.xml, not an empty
    // suite that CI shows green.
    std::filesystem::create_directories(scratch / "two");
    write_run_index(scratch.path(), {scratch / "one", scratch / "two"});
    const std::string with_incomplete = read_file(scratch / "checks.xml");
    EXPECT_NE(with_incomplete.find("<testsuites name=\"swellcheck\" tests=\"3\" failures=\"2\""),
              std::string::npos) << with_incomplete;
    EXPECT_NE(with_incomplete.find("name=\"summary.json\""), std::string::npos) << with_incomplete;

    scratch.write("one/summary.json", R"({"checks": [{"name": "a"}]})");
    EXPECT_THROW(read_scene_checks(scratch / "one"), rundir::InputError);
  }

  TEST(ReportCommand, RunWithoutSummaryIsBadInputNamingTheFile)
  {
    const ScratchDirectory scratch;
    std::filesystem::create_directories(scratch / "scene");
    scratch.write("scene/used.prm", "");
    const auto result = run_swellcheck({"report", (scratch / "scene").string()});
    EXPECT_EQ(result.status, rundir::exit_status::bad_input) << result.err;
    EXPECT_NE(result.err.find((scratch / "scene" / "summary.json").string()), std::string::npos)
      << result.err;
    EXPECT_NE(result.err.find("missing"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(scratch / "scene" / "report" / "index.html"));
  }
} // namespace swellcheck::reports
