// The scene run by YADE (label external: needs Debian's yade, which
// swellcheck.sh installs; skipped with one line without it): it passes the
// same verdict, agrees with swellcheck's DEM on the same sample, and a YADE
// law that is not the scene's is caught by the side-by-side checks.
#include "pipeline/yade_engine.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"

#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace swellcheck::pipeline
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  namespace
  {
    const nlohmann::json &check_named(const nlohmann::json &checks, const std::string &name)
    {
      for (const auto &c : checks)
        if (c.at("name") == name)
          return c;
      ADD_FAILURE() << "no check " << name;
      static const nlohmann::json none = nlohmann::json::object();
      return none;
    }
  } // namespace

  TEST(YadeEngine, VerifyByYadeAgreesWithSwellchecksDemAndAStifferYadeLawIsCaught)
  {
    if (yade_command().empty())
      GTEST_SKIP() << "yade is not installed (Debian: apt-get install yade; swellcheck.sh installs it)";
    const ScratchDirectory dir;
    const auto verify = run_swellcheck({"verify", "--engine", "yade", "small-swelling", "--out", dir.path().string()});
    ASSERT_EQ(verify.status, rundir::exit_status::success) << verify.err;
    const auto own = dir / "small-swelling", yade = dir / "small-swelling-yade";
    // YADE's run passes the same verdict.
    const nlohmann::json summary = rundir::read_json_file(yade / "summary.json");
    EXPECT_EQ(summary.at("verdict"), "pass");
    EXPECT_EQ(summary.at("dem_engine").at("name"), "yade");
    // And agrees with swellcheck's DEM on the same sample: E, R(t) and the
    // first break (time and bond) within ten times the laws' second-order
    // difference (compare/engine_agreement.cc), which is 1%.
    const nlohmann::json engines = rundir::read_json_file(yade / "engines.json");
    EXPECT_EQ(engines.at("agreement"), "pass");
    for (const char *name : {"engines.E", "engines.radius_difference_over_growth", "engines.bond_forces",
                             "engines.first_break_time",
                             "engines.first_break_bond", "engines.strength_ratio"})
      {
        const auto &c = check_named(engines.at("checks"), name);
        EXPECT_TRUE(c.value("pass", false)) << name << " = " << c.value("value", 0.0);
      }
    // After it, the cascade (advisory): at least half of swellcheck's breaks
    // broken bond for bond in the same order (all 34 when this was written).
    EXPECT_TRUE(check_named(engines.at("checks"), "engines.breaks_in_the_same_order").value("pass", false));
    EXPECT_EQ(engines.at("engines")[0].at("first_break").at("i"), engines.at("engines")[1].at("first_break").at("i"));
    EXPECT_EQ(engines.at("engines")[0].at("first_break").at("j"), engines.at("engines")[1].at("first_break").at("j"));
    const std::string report = read_file(yade / "report/index.html");
    EXPECT_NE(report.find("id=\"engines\""), std::string::npos);
    EXPECT_NE(report.find("fig-engines-radius"), std::string::npos);

    // The same script with a bond normal stiffness 5% above the scene's:
    // YADE runs, its own verdict may still pass (E is fitted), but the side
    // by side must catch the other law.
    const auto stiff = dir / "stiff";
    std::filesystem::copy(yade, stiff, std::filesystem::copy_options::recursive);
    std::filesystem::remove_all(stiff / "dem");
    std::string script = read_file(stiff / "yade/run_scene.py");
    const std::string law = "phys.kn, phys.ks, phys.kr, phys.ktw = E_N, E_T, E_G, 0.0";
    const auto        at  = script.find(law);
    ASSERT_NE(at, std::string::npos) << "the script no longer sets the bond stiffness so";
    script.replace(at, law.size(), "phys.kn, phys.ks, phys.kr, phys.ktw = 1.05 * E_N, E_T, E_G, 0.0");
    std::ofstream(stiff / "yade/run_scene.py") << script;
    const std::string command = yade_command() + " -n -x -j1 " + (stiff / "yade/run_scene.py").string() +
                                " --out " + (stiff / "dem").string() + " > " + (stiff / "yade.log").string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << read_file(stiff / "yade.log");
    const auto compare = run_swellcheck({"compare", stiff.string(), "--against", own.string()});
    EXPECT_EQ(compare.status, rundir::exit_status::failure) << compare.err;
    const nlohmann::json caught = rundir::read_json_file(stiff / "engines.json");
    EXPECT_EQ(caught.at("agreement"), "fail");
    EXPECT_FALSE(check_named(caught.at("checks"), "engines.E").value("pass", true));
  }
} // namespace swellcheck::pipeline
