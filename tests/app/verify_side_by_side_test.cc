// `swellcheck verify --jobs 2` runs its scenes side by side in child
// processes (app/verify_side_by_side.h) and must give what one after another
// gives: the same exit status, the same checks with the same values, the
// progress of each scene in order, and one run index. Runs the real binary:
// only it can start its children.
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace swellcheck::app
{
  namespace
  {
    using testing::ScratchDirectory;

    testing::CommandResult run_binary(const std::string &arguments)
    {
      return testing::run_shell(std::string(SWELLCHECK_BINARY_DIR) + "/app/swellcheck " + arguments);
    }

    /// The checks of a scene's summary.json: name -> (passed, value).
    nlohmann::json checks_of(const std::filesystem::path &summary)
    {
      const auto json = nlohmann::json::parse(testing::read_file(summary));
      nlohmann::json checks = nlohmann::json::object();
      for (const auto &c : json.at("checks"))
        checks[c.at("name").get<std::string>()] = {c.value("passed", false), c.value("value", nlohmann::json())};
      return checks;
    }
  } // namespace

  TEST(VerifySideBySide, GivesWhatOneAfterAnotherGives)
  {
    const ScratchDirectory dir;
    const auto one_by_one = run_binary("verify small-swelling uniform --jobs 1 --out " + (dir / "serial").string());
    const auto side_by_side =
      run_binary("verify small-swelling uniform --jobs 2 --out " + (dir / "parallel").string());
    EXPECT_EQ(side_by_side.status, one_by_one.status) << side_by_side.out;
    EXPECT_NE(side_by_side.out.find("2 side by side"), std::string::npos) << side_by_side.out;
    // Each scene's progress, relayed in the scenes' order.
    const auto first = side_by_side.out.find("[1/2 small-swelling] dem");
    const auto second = side_by_side.out.find("[2/2 uniform] dem");
    ASSERT_NE(first, std::string::npos) << side_by_side.out;
    ASSERT_NE(second, std::string::npos) << side_by_side.out;
    EXPECT_LT(first, second);
    for (const char *scene : {"small-swelling", "uniform"})
      {
        const auto serial = checks_of(dir / "serial" / scene / "summary.json");
        const auto parallel = checks_of(dir / "parallel" / scene / "summary.json");
        EXPECT_FALSE(serial.empty()) << scene;
        EXPECT_EQ(parallel, serial) << scene;
      }
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "parallel" / "index.html"));
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "parallel" / "checks.xml"));
  }
} // namespace swellcheck::app

namespace swellcheck::app
{
  TEST(VerifyQuasiStatic, ScenesRunByTheQuasiStaticMethodPassAndSaySo)
  {
    // --set reaches every scene, in this process and in the side-by-side
    // children: each run's used.prm, run.json and verdict say which method.
    testing::ScratchDirectory dir;
    const auto run = run_binary("verify small-swelling uniform --set Integration/method=quasi-static --jobs 2 --out " +
                                dir.path().string());
    EXPECT_EQ(run.status, 0) << run.out;
    for (const char *scene : {"small-swelling", "uniform"})
      {
        const auto info = nlohmann::json::parse(testing::read_file(dir.path() / scene / "dem/run.json"));
        EXPECT_EQ(info.at("method"), "quasi-static") << scene;
        EXPECT_GT(info.at("quasi_static").at("equilibria").get<int>(), 0) << scene;
        EXPECT_NE(testing::read_file(dir.path() / scene / "used.prm").find("set method"), std::string::npos);
        const auto summary = nlohmann::json::parse(testing::read_file(dir.path() / scene / "summary.json"));
        EXPECT_EQ(summary.at("verdict"), "pass") << scene;
        EXPECT_EQ(summary.at("dem_engine").at("method"), "quasi-static") << scene;
        EXPECT_NE(testing::read_file(dir.path() / scene / "report/index.html").find("by the <b>quasi-static</b> method"),
                  std::string::npos)
          << scene;
      }
    // A key the scenes do not have, or a value outside its pattern: bad input.
    const auto unknown = run_binary("verify small-swelling --set Integration/methd=quasi-static --out " +
                                    dir.path().string());
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.out.find("Integration/methd is not a scene key"), std::string::npos) << unknown.out;
    const auto wrong = run_binary("dem small-swelling --set Integration/method=static --out " + dir.path().string());
    EXPECT_EQ(wrong.status, 2);
    EXPECT_NE(wrong.out.find("does not match"), std::string::npos) << wrong.out;
  }
} // namespace swellcheck::app
