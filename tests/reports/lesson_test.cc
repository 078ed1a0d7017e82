// `swellcheck lesson` (pipeline/lesson.h, reports/lesson_page.h): the
// lesson's scenes run, the page holds every step with its runs, sliders and
// questions answered from the runs, and in headless Chromium it loads from
// disk without a console message, HTML Tidy finds nothing to say of it, and
// moving a slider (by the page's URL
// fragment, which the page's script reads, and by dragging it with the mouse
// through the DevTools protocol) changes that run's picture and nothing
// above it. Screenshots are kept in build/tests/reports/lesson/.
// Eight steps: one particle, a homothety, a gradient, coarse graining (an
// annulus-width slider), the continuum, the fit of E, strength, cracks.
#include "tests/test_support.h"

#include "rundir/errors.h"

#include <nlohmann/json.hpp>

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  namespace
  {
    /// The rows [from, to) of a PNG as ARGB pixels; empty if it cannot be read.
    std::vector<std::uint32_t> png_rows(const std::filesystem::path &png, const int from, const int to, int &width)
    {
      cairo_surface_t *surface = cairo_image_surface_create_from_png(png.c_str());
      std::vector<std::uint32_t> pixels;
      width = 0;
      if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
        {
          cairo_surface_flush(surface);
          width = cairo_image_surface_get_width(surface);
          const int height = cairo_image_surface_get_height(surface);
          const int stride = cairo_image_surface_get_stride(surface);
          const unsigned char *data = cairo_image_surface_get_data(surface);
          for (int y = std::max(0, from); y < std::min(height, to); ++y)
            for (int x = 0; x < width; ++x)
              pixels.push_back(reinterpret_cast<const std::uint32_t *>(data + y * stride)[x]);
        }
      cairo_surface_destroy(surface);
      return pixels;
    }
  } // namespace

  TEST(Lesson, RunsItsScenesAndWritesEveryStepWithSlidersAndAnsweredQuestions)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"lesson", "--out", dir.path().string()});
    ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
    const auto page_file = dir / "lesson/index.html";
    const std::string page = read_file(page_file);
    EXPECT_LT(page.size(), 3u << 20) << "a few MB at most";
    for (const char *step : {"one-particle", "homothety", "gradient", "coarse-graining", "continuum", "modulus",
                             "strength", "cracks"})
      EXPECT_NE(page.find("<section id=\"" + std::string(step) + "\" class=\"lesson-step\">"), std::string::npos) << step;
    for (const char *run : {"one-particle", "homothety", "gradient", "shrinkage"})
      for (const char *part : {"-run-network", "-run-slider", "-run-play", "-run-radius"})
        EXPECT_NE(page.find("id=\"" + std::string(run) + part + "\""), std::string::npos) << run << part;
    // The coarse-graining widget (its annulus-width slider) and the continuum's figure.
    EXPECT_NE(page.find("id=\"gradient-run-cg-width\""), std::string::npos);
    EXPECT_NE(page.find("<figure><svg"), std::string::npos);
    std::size_t questions = 0;
    for (auto at = page.find("<details class=\"question\">"); at != std::string::npos;
         at = page.find("<details class=\"question\">", at + 1))
      ++questions;
    EXPECT_EQ(questions, 8u);
    // The answers quote the runs' own checks, with their values.
    EXPECT_NE(page.find("single_particle.ring_mean_force_over_radial</code> = "), std::string::npos);
    EXPECT_NE(page.find("uniform.max_force_over_yield</code> = "), std::string::npos);
    // Each answer's conclusion is drawn from its run's values: these are
    // the physics' answers, so a wrong run shows here as a wrong word.
    EXPECT_NE(page.find("Tension. From this run: "), std::string::npos);
    EXPECT_NE(page.find("Small: at most "), std::string::npos);
    EXPECT_NE(page.find("Near the center: the first break at r/R = "), std::string::npos);
    EXPECT_NE(page.find("Tension in this run: sigma<sub>tt</sub> = -"), std::string::npos);
    EXPECT_NE(page.find("No, 2 times: stress amplitude ratio paper / rate-exact, first order = 2:"), std::string::npos);
    EXPECT_NE(page.find("The exact solution's in this run: E = "), std::string::npos);
    EXPECT_NE(page.find("At the edge: r/R = "), std::string::npos);
    EXPECT_NE(page.find("and the main crack ran inward, to r/R = "), std::string::npos);
    // What the lesson teaches, its runs verify: each passes its own checks.
    for (const char *run : {"lesson-one-particle", "lesson-homothety", "lesson-gradient", "lesson-shrinkage"})
      {
        const auto summary = nlohmann::json::parse(read_file(dir / "lesson/runs" / run / "summary.json"));
        EXPECT_EQ(summary.at("verdict"), "pass") << run;
      }
    EXPECT_NE(page.find("sigma<sub>th</sub> / sigma<sup>y</sup> = "), std::string::npos);
    // The data: every run's snapshots, one slider position each.
    const auto begin = page.find("<script type=\"application/json\" id=\"lesson-data\">");
    ASSERT_NE(begin, std::string::npos);
    const auto start = page.find('>', begin) + 1;
    const nlohmann::json data = nlohmann::json::parse(page.substr(start, page.find("</script>", start) - start));
    const auto gradient_snapshots = data.at("runs").at("gradient-run").at("snapshots").size();
    EXPECT_EQ(gradient_snapshots, 32u); // every 20 from 0 to 600 (31), and the final state
    EXPECT_NE(page.find("id=\"gradient-run-slider\" min=\"0\" max=\"" + std::to_string(gradient_snapshots - 1) + "\""),
              std::string::npos);

    // HTML Tidy (Debian's tidy, which swellcheck.sh installs): neither an
    // error nor a warning. Red on a page with an unclosed element.
    if (std::filesystem::exists("/usr/bin/tidy"))
      {
        const auto tidy_log = dir / "tidy.log";
        EXPECT_EQ(std::system(("/usr/bin/tidy -errors -quiet --show-warnings yes " + page_file.string() + " > " +
                               tidy_log.string() + " 2>&1")
                                .c_str()),
                  0)
          << read_file(tidy_log);
        EXPECT_EQ(read_file(tidy_log), "");
        const auto bad = dir.write("bad.html", "<!DOCTYPE html><html><head><title>x</title></head><body><div><p>x</body></html>");
        EXPECT_NE(std::system(("/usr/bin/tidy -errors -quiet --show-warnings yes " + bad.string() + " > /dev/null 2>&1").c_str()), 0);
      }
    const std::filesystem::path chromium = "/usr/bin/chromium";
    if (!std::filesystem::exists(chromium))
      GTEST_SKIP() << chromium << " is not installed: the lesson is not opened in a browser";
    const auto kept = std::filesystem::path(SWELLCHECK_BINARY_DIR) / "tests/reports/lesson";
    std::filesystem::create_directories(kept);
    const auto open = [&](const std::string &what, const std::string &fragment, const std::string &name) {
      const auto log = kept / (name + ".log");
      const std::string command =
        chromium.string() + " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
        "--disable-component-update --disable-sync --enable-logging=stderr --v=0 --user-data-dir=" +
        (dir / ("profile-" + name)).string() + " --window-size=1100,4000 " + what + " 'file://" + page_file.string() +
        fragment + "' > " + (kept / (name + ".out")).string() + " 2> " + log.string();
      EXPECT_EQ(std::system(command.c_str()), 0) << read_file(log);
      return read_file(log);
    };
    // Loaded from disk: the script ran to its end, and no console message.
    const std::string dom_log = open("--dump-dom", "", "dom");
    EXPECT_NE(read_file(kept / "dom.out").find("data-lesson-ready=\"yes\""), std::string::npos);
    EXPECT_EQ(dom_log.find("CONSOLE"), std::string::npos) << dom_log;
    // The gradient run's slider at its first and its last snapshot.
    const auto first = kept / "gradient-first.png", last = kept / "gradient-last.png";
    const std::string first_log = open("--screenshot=" + first.string(), "#gradient-run=0", "gradient-first");
    const std::string last_log =
      open("--screenshot=" + last.string(), "#gradient-run=" + std::to_string(gradient_snapshots - 1), "gradient-last");
    EXPECT_EQ(first_log.find("CONSOLE"), std::string::npos) << first_log;
    EXPECT_EQ(last_log.find("CONSOLE"), std::string::npos) << last_log;
    // Above the third step (its section starts below 2000 px at this width)
    // the two pictures are the same; below, the network has changed.
    int width_a = 0, width_b = 0;
    const auto top_a = png_rows(first, 0, 2000, width_a), top_b = png_rows(last, 0, 2000, width_b);
    ASSERT_FALSE(top_a.empty());
    EXPECT_EQ(width_a, width_b);
    EXPECT_TRUE(top_a == top_b) << "the steps above the gradient run changed with its slider";
    const auto bottom_a = png_rows(first, 2000, 4000, width_a), bottom_b = png_rows(last, 2000, 4000, width_b);
    std::size_t changed = 0;
    for (std::size_t k = 0; k < std::min(bottom_a.size(), bottom_b.size()); ++k)
      changed += bottom_a[k] != bottom_b[k];
    EXPECT_GT(changed, 10000u) << "the gradient run's picture did not change with its slider";

    // A person's move: the gradient run's slider dragged with the mouse
    // through the DevTools protocol (tests/reports/drive_slider.mjs, on
    // Node's own WebSocket), with the pictures of its canvas and of the
    // first step's taken before and after.
    if (std::system("node --experimental-websocket -e \"process.exit(typeof WebSocket === 'function' ? 0 : 1)\" "
                    "> /dev/null 2>&1") != 0)
      GTEST_SKIP() << "node with a WebSocket (Node 20 or later) is not installed: the slider is not dragged";
    const auto driver = std::filesystem::path(SWELLCHECK_SOURCE_DIR) / "tests/reports/drive_slider.mjs";
    const auto drag   = kept / "drag";
    std::filesystem::create_directories(drag);
    const std::string command = "timeout 120 node --experimental-websocket " + driver.string() + " " +
                                chromium.string() + " 'file://" + page_file.string() + "' " +
                                (dir / "profile-drag").string() + " " + drag.string() +
                                " gradient-run-slider gradient-run-network one-particle-run-network"
                                " one-particle coarse-graining strength > " +
                                (drag / "result.json").string() + " 2> " + (drag / "driver.log").string();
    ASSERT_EQ(std::system(command.c_str()), 0) << read_file(drag / "driver.log");
    const nlohmann::json moved = nlohmann::json::parse(read_file(drag / "result.json"));
    EXPECT_EQ(moved.at("before").at("value"), "0");
    EXPECT_NE(moved.at("after").at("value"), "0") << "the drag did not move the slider";
    EXPECT_NE(moved.at("before").at("label"), moved.at("after").at("label"));
    EXPECT_TRUE(moved.at("messages").empty()) << moved.at("messages").dump();
    int w1 = 0, w2 = 0;
    const auto moved_before = png_rows(drag / "moved-before.png", 0, 1 << 20, w1);
    const auto moved_after  = png_rows(drag / "moved-after.png", 0, 1 << 20, w2);
    ASSERT_FALSE(moved_before.empty());
    EXPECT_FALSE(moved_before == moved_after) << "the gradient run's canvas did not change with the drag";
    const auto still_before = png_rows(drag / "still-before.png", 0, 1 << 20, w1);
    const auto still_after  = png_rows(drag / "still-after.png", 0, 1 << 20, w2);
    ASSERT_FALSE(still_before.empty());
    EXPECT_TRUE(still_before == still_after) << "the first step's canvas changed with another run's slider";
    // Screenshots of three steps, kept with the build output.
    for (const char *step : {"one-particle", "coarse-graining", "strength"})
      {
        int width = 0;
        EXPECT_FALSE(png_rows(drag / ("step-" + std::string(step) + ".png"), 0, 10, width).empty()) << step;
      }
  }
} // namespace swellcheck::reports
